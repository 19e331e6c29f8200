#pragma once
// Runs case processes, N at a time: each case is `chipdem run DIR/cases/<id>/scene.toml --out
// DIR/cases/<id> --quiet` as its own process (fork/exec of the chipdem executable), with its
// output in log.txt and its pid in running.pid while it runs. A case process gets SIGTERM when
// the study process dies (PR_SET_PDEATHSIG; kill -9 included): it checkpoints and exits, and
// no orphan goes on writing into the study's folder. Separate processes isolate
// crashes, let each run choose its own threads, and make kill/resume behave as on a cluster.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace chipdem::studies {

struct CaseJob {
  std::string id;
  std::vector<std::string> argv;  // argv[0] is the executable
  std::string log_path;           // stdout and stderr of the process
  std::string pid_path;           // holds the pid while the process runs
  std::vector<std::string> env;   // "NAME=value" entries added to (or replacing in) the environment
};

struct CaseProcessResult {
  std::string id;
  int exit_code = -1;    // when it exited
  int signal = 0;        // when a signal ended it
  double wall_s = 0;
  double cpu_s = 0;      // user + system CPU time of the process and its children (rusage)
  std::string describe() const;  // "exit 3", "killed by signal 9 (Killed)"
};

struct LaunchCallbacks {
  // Prepares the case folder; may change the job (a case found resumable after a wait) or
  // return false: not to be started (its result is on disk already, or a stop came).
  std::function<bool(CaseJob&)> before_start;
  std::function<void(const CaseJob&)> started;
  std::function<void(const CaseProcessResult&)> finished;
  std::function<void()> tick;  // a few times a second while cases run (progress display)
};

// Runs every job, at most `jobs` at once, in order. When *stop becomes true, sends SIGTERM to the
// running processes (they close their run.h5 as interrupted), waits for them, starts no more and
// returns what finished. Throws StudyError when a process cannot be started.
std::vector<CaseProcessResult> runCaseProcesses(const std::vector<CaseJob>& jobs, int max_parallel,
                                                const std::atomic<bool>* stop, const LaunchCallbacks& callbacks);

// The cores this process may use (sched_getaffinity), at least 1.
int availableCores();

// The path of the running executable (/proc/self/exe).
std::string currentExecutable();

}  // namespace chipdem::studies
