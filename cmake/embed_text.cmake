# Writes INPUT's text into OUTPUT as a C++ raw string constant named NAME (default:
# kEmbeddedDefaultScene) in namespace chipdem.
if(NOT DEFINED NAME)
  set(NAME kEmbeddedDefaultScene)
endif()
file(READ ${INPUT} CONTENT)
file(WRITE ${OUTPUT} "#pragma once\n// Generated from ${INPUT}; do not edit.\nnamespace chipdem {\ninline constexpr const char* ${NAME} = R\"chipdem_toml(${CONTENT})chipdem_toml\";\n}\n")
