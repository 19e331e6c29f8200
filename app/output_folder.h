#pragma once
// Every command's output folder: created when missing and checked writable before anything is
// computed; otherwise kExitIoError with a message naming the folder (as in every command).
#include <string>

#include "cli/exit_codes.h"

namespace chipdem::app {

// kExitOk, or kExitIoError after a line on stderr starting with "chipdem COMMAND: ".
ExitCode prepareOutputFolder(const std::string& command, const std::string& dir);

}  // namespace chipdem::app
