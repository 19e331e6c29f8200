#include "engine/io/run_folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace chipdem {
namespace {

long pidIn(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::strtol(text, nullptr, 10) : 0;
}

// The lock file may have been deleted (its run ended) between our open and our flock: then we
// hold a lock on a file nobody else can find, and must lock the path's current file instead.
bool stillThePathsFile(int fd, const std::string& path) {
  struct stat held {}, named {};
  return fstat(fd, &held) == 0 && stat(path.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
         held.st_dev == named.st_dev;
}

}  // namespace

std::string runFolderLockPath(const std::string& dir) {
  return (std::filesystem::path(dir) / ".chipdem.lock").string();
}

std::optional<RunFolderLock> RunFolderLock::tryAcquire(const std::string& dir, long* holder_pid) {
  const std::string path = runFolderLockPath(dir);
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      if (holder_pid) *holder_pid = pidIn(fd);
      ::close(fd);
      return std::nullopt;
    }
    if (!stillThePathsFile(fd, path)) {
      ::close(fd);
      continue;
    }
    const std::string pid = std::to_string(static_cast<long>(getpid())) + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      ::close(fd);
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    return RunFolderLock(path, fd);
  }
}

RunFolderLock::RunFolderLock(RunFolderLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

RunFolderLock::~RunFolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: a run starting now finds it gone and makes its own
  ::close(fd_);
}

std::optional<long> runFolderLockHolder(const std::string& dir) {
  const std::string path = runFolderLockPath(dir);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<long> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) holder = pidIn(fd);
  ::close(fd);  // also releases the shared lock, when it was free
  return holder;
}

}  // namespace chipdem
