#pragma once
// SIGINT/SIGTERM request a clean stop: the run finishes its step, closes its outputs and
// exits with kExitInterrupted. Where nothing is worth saving yet (the run's setup) the first
// signal stops at once instead, and so does a second signal anywhere: a message on stderr,
// the run folder's lock file deleted, exit kExitInterrupted.
#include <atomic>
#include <string>

namespace chipdem::app {
const std::atomic<bool>& installStopSignals();

// From now on, the first signal prints `message` and exits at once (a phase that cannot stop
// cleanly at a step's end, and has nothing to save); an empty message returns to the clean stop.
void stopAtOnceOnSignal(const std::string& message);

// The file a stop at once deletes (the run folder's lock: a process ending this way still
// leaves no lock file behind).
void removeOnStopAtOnce(const std::string& path);
}  // namespace chipdem::app
