#include "app/output_folder.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"

namespace chipdem::app {

ExitCode prepareOutputFolder(const std::string& command, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::cerr << "chipdem " << command << ": cannot create output folder '" << dir << "': "
              << (ec ? ec.message() : "it exists and is not a folder") << "\n";
    return kExitIoError;
  }
  if (access(dir.c_str(), W_OK) != 0) {
    std::cerr << "chipdem " << command << ": output folder '" << dir << "' is not writable\n";
    return kExitIoError;
  }
  return kExitOk;
}

}  // namespace chipdem::app
