#include "engine/run/checkpointer.h"

#include <utility>

namespace chipdem {

Checkpointer::Checkpointer(const RunContext& run, const ForceSampler& forces, const SteadyForceStop& stop,
                           const RunClock& clock, CheckpointHeader header, std::string path, long checkpoint_steps,
                           double wall_interval_s)
    : RunObserver(Trigger{checkpoint_steps}),
      run_(run),
      forces_(forces),
      stop_(stop),
      clock_(clock),
      header_(std::move(header)),
      path_(std::move(path)),
      wall_interval_s_(wall_interval_s),
      last_written_(clock.started()) {}

bool Checkpointer::due(long steps) const {
  if (steps >= run_.setup.total_steps || stop_.resolved()) return false;
  return RunObserver::due(steps) || (wall_interval_s_ > 0 && kWallClockLook(steps) &&
                                      RunClock::secondsSince(last_written_) >= wall_interval_s_);
}

void Checkpointer::write() {
  run_.writer.flush();  // run.h5 holds every sample and frame the checkpoint counts
  RunLoopState loop;
  forces_.save(loop);
  loop.frames = run_.writer.frames();
  loop.samples = run_.writer.samples();
  loop.frame_times = run_.writer.frameTimes();
  loop.wall_s = clock_.total();
  writeCheckpoint(path_, header_, run_.world(), run_.sim.saveState(), loop);
  last_written_ = RunClock::Clock::now();
}

}  // namespace chipdem
