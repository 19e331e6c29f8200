#include "app/signal_flag.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

#include "cli/exit_codes.h"

namespace chipdem::app {
namespace {
std::atomic<bool> g_stop{false};
// Copies the handler reads; each is written whole before its pointer is published and never
// freed (a handful per process), so the handler never sees a string being changed.
std::atomic<const char*> g_at_once_message{nullptr};
std::atomic<const char*> g_remove_path{nullptr};
constexpr char kSecondSignal[] = "chipdem: second stop signal: stopped at once (the last checkpoint stays)\n";
// Until a command takes over (and in commands that never do): nothing to save, stop at once.
constexpr char kBeforeTheCommand[] = "chipdem: interrupted: stopped at once (nothing to save)\n";

const char* lastingCopy(const std::string& text) {
  char* copy = new char[text.size() + 1];
  std::memcpy(copy, text.c_str(), text.size() + 1);
  return copy;
}

// Only async-signal-safe calls: write, unlink, _exit.
extern "C" void onStopSignal(int) {
  const char* at_once = g_at_once_message.load();
  const bool first = !g_stop.exchange(true);
  if (first && !at_once) return;  // the run stops cleanly at the end of its step
  const char* message = at_once ? at_once : kSecondSignal;
  (void)!write(STDERR_FILENO, message, std::strlen(message));
  if (const char* path = g_remove_path.load()) unlink(path);
  _exit(kExitInterrupted);
}

// Installed before anything else runs, the shared libraries' initialisers included (VTK's take
// a fifth of a second): a signal in that time is answered like any other, not by the default
// action (a death by SIGTERM with no message).
extern "C" void installEarlyStopSignals(int, char**, char**) {
  g_at_once_message.store(kBeforeTheCommand);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}
__attribute__((section(".preinit_array"), used)) void (*const kEarlyStopSignals)(int, char**, char**) =
    installEarlyStopSignals;
}  // namespace

const std::atomic<bool>& installStopSignals() {
  // The command now stops cleanly on the first signal (or says otherwise with stopAtOnceOnSignal).
  const char* early = kBeforeTheCommand;
  g_at_once_message.compare_exchange_strong(early, nullptr);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  // A file-size limit (ulimit -f, a batch system's quota) makes write() fail with EFBIG
  // instead of killing the process, so the run reports it and keeps its last checkpoint.
  std::signal(SIGXFSZ, SIG_IGN);
  return g_stop;
}

void stopAtOnceOnSignal(const std::string& message) {
  g_at_once_message.store(message.empty() ? nullptr : lastingCopy(message + "\n"));
}

void removeOnStopAtOnce(const std::string& path) { g_remove_path.store(path.empty() ? nullptr : lastingCopy(path)); }

}  // namespace chipdem::app
