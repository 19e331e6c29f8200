# What every command's entry point shares: its exit codes (header only, below the engine's users).
add_library(cli INTERFACE)
chipdem_include_folders(cli INTERFACE cli)
