#pragma once
// DIR/.chipdem.lock: one chipdem run writes into a run folder at a time. The lock is an flock
// on that file, held for the run's life and released by the kernel however the process ends
// (kill -9 too); the file holds the writer's pid and is deleted when the run ends normally.
#include <optional>
#include <string>

namespace chipdem {

std::string runFolderLockPath(const std::string& dir);

class RunFolderLock {
 public:
  // Takes DIR's lock, or returns nullopt when a live process holds it (its pid in *holder_pid,
  // 0 when unknown). Throws std::runtime_error (naming the file) when it cannot be created.
  static std::optional<RunFolderLock> tryAcquire(const std::string& dir, long* holder_pid = nullptr);
  RunFolderLock(RunFolderLock&& other) noexcept;
  RunFolderLock& operator=(RunFolderLock&&) = delete;
  RunFolderLock(const RunFolderLock&) = delete;
  ~RunFolderLock();  // deletes the file, then releases the lock
  const std::string& path() const { return path_; }

 private:
  RunFolderLock(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

// The pid of the live process holding DIR's lock (0 when it wrote none), or nullopt when no
// process holds it. Creates nothing.
std::optional<long> runFolderLockHolder(const std::string& dir);

}  // namespace chipdem
