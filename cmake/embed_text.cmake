# Writes INPUT's text into OUTPUT as a C++ raw string constant.
file(READ ${INPUT} CONTENT)
file(WRITE ${OUTPUT} "#pragma once\n// Generated from ${INPUT}; do not edit.\nnamespace chipdem {\ninline constexpr const char* kEmbeddedDefaultScene = R\"chipdem_toml(${CONTENT})chipdem_toml\";\n}\n")
