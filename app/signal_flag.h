#pragma once
// SIGINT/SIGTERM request a clean stop: the run finishes its step, closes its outputs and
// exits with kExitInterrupted. A second signal falls back to the default (immediate) action.
#include <atomic>

namespace chipdem::app {
const std::atomic<bool>& installStopSignals();
}  // namespace chipdem::app
