#include "studies/case_launcher.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "studies/study_error.h"

namespace chipdem::studies {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  pid_t pid;
  std::size_t job;
  Clock::time_point start;
};

// In the child: dies with the study (SIGTERM when the forking process ends; a study that died
// before this line is seen as a changed parent), stdout/stderr to the log, then exec. Only
// async-signal-safe calls here.
[[noreturn]] void execChild(const std::vector<char*>& argv, const std::vector<char*>& envp, int log_fd,
                            pid_t study_pid) {
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;  // the study's handler would only note a stop, and exec is near
  sigaction(SIGTERM, &default_action, nullptr);
  sigaction(SIGINT, &default_action, nullptr);
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != study_pid) _exit(128 + SIGTERM);
  dup2(log_fd, STDOUT_FILENO);
  dup2(log_fd, STDERR_FILENO);
  close(log_fd);
  int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
  execve(argv[0], argv.data(), envp.data());
  const char message[] = "chipdem study: cannot execute the case process\n";
  (void)!write(STDERR_FILENO, message, sizeof message - 1);
  _exit(127);
}

// The parent's environment with the job's entries replacing those of the same name (built
// before fork: the child only calls exec).
std::vector<std::string> environmentFor(const CaseJob& job) {
  std::vector<std::string> environment;
  auto nameOf = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  for (char** entry = environ; entry && *entry; ++entry) {
    const std::string text(*entry);
    const bool replaced = std::any_of(job.env.begin(), job.env.end(),
                                      [&](const std::string& e) { return nameOf(e) == nameOf(text); });
    if (!replaced) environment.push_back(text);
  }
  environment.insert(environment.end(), job.env.begin(), job.env.end());
  return environment;
}

pid_t startJob(const CaseJob& job) {
  const int log_fd = open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw StudyError("cannot write '" + job.log_path + "': " + std::strerror(errno));
  std::vector<char*> argv;
  for (const std::string& arg : job.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const std::vector<std::string> environment = environmentFor(job);
  std::vector<char*> envp;
  for (const std::string& entry : environment) envp.push_back(const_cast<char*>(entry.c_str()));
  envp.push_back(nullptr);
  const pid_t study_pid = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log_fd);
    throw StudyError(std::string("cannot start a case process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    fcntl(log_fd, F_SETFD, 0);
    execChild(argv, envp, log_fd, study_pid);
  }
  close(log_fd);
  std::ofstream(job.pid_path) << pid << "\n";
  return pid;
}

CaseProcessResult resultOf(const CaseJob& job, int status, Clock::time_point start, const struct rusage& usage) {
  CaseProcessResult result;
  result.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  result.id = job.id;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::error_code ec;
  std::filesystem::remove(job.pid_path, ec);
  return result;
}

// Reaps the processes that ended; returns true when any did.
bool reapFinished(std::vector<Running>& running, const std::vector<CaseJob>& jobs, const LaunchCallbacks& callbacks,
                  std::vector<CaseProcessResult>& results) {
  bool any = false;
  for (auto it = running.begin(); it != running.end();) {
    int status = 0;
    struct rusage usage {};
    const pid_t done = wait4(it->pid, &status, WNOHANG, &usage);
    if (done == it->pid || (done < 0 && errno == ECHILD)) {
      results.push_back(resultOf(jobs[it->job], status, it->start, usage));
      if (callbacks.finished) callbacks.finished(results.back());
      it = running.erase(it);
      any = true;
    } else {
      ++it;
    }
  }
  return any;
}

}  // namespace

std::string CaseProcessResult::describe() const {
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit " + std::to_string(exit_code);
}

std::vector<CaseProcessResult> runCaseProcesses(const std::vector<CaseJob>& jobs, int max_parallel,
                                                const std::atomic<bool>* stop, const LaunchCallbacks& callbacks) {
  std::vector<CaseProcessResult> results;
  std::vector<Running> running;
  std::size_t next = 0;
  bool stopping = false;
  const auto stopRequested = [&] { return stop && stop->load(); };
  while (next < jobs.size() || !running.empty()) {
    while (!stopRequested() && next < jobs.size() && static_cast<int>(running.size()) < std::max(1, max_parallel)) {
      CaseJob job = jobs[next];
      if (!callbacks.before_start || callbacks.before_start(job)) {
        running.push_back(Running{startJob(job), next, Clock::now()});
        if (callbacks.started) callbacks.started(job);
      }
      ++next;
    }
    if (stopRequested() && !stopping) {
      stopping = true;
      for (const Running& r : running) kill(r.pid, SIGTERM);
    }
    if (stopping && running.empty()) break;
    if (!reapFinished(running, jobs, callbacks, results)) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (callbacks.tick) callbacks.tick();
  }
  return results;
}

int availableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::string currentExecutable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : path.string();
}

}  // namespace chipdem::studies
