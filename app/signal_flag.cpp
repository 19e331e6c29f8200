#include "app/signal_flag.h"

#include <csignal>

namespace chipdem::app {
namespace {
std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int sig) {
  g_stop.store(true);
  std::signal(sig, SIG_DFL);
}
}  // namespace

const std::atomic<bool>& installStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  // A file-size limit (ulimit -f, a batch system's quota) makes write() fail with EFBIG
  // instead of killing the process, so the run reports it and keeps its last checkpoint.
  std::signal(SIGXFSZ, SIG_IGN);
  return g_stop;
}

}  // namespace chipdem::app
