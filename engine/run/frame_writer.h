#pragma once
// The frame writer: the discs' state into run.h5's /frames every frame interval, with the
// forces of the last sample.
#include "engine/run/force_sampler.h"
#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"

namespace chipdem {

class FrameWriter : public RunObserver {
 public:
  FrameWriter(const RunContext& run, const ForceSampler& forces, long frame_steps)
      : RunObserver(Trigger{frame_steps}), run_(run), forces_(forces) {}
  void act() override {
    run_.writer.writeFrame(run_.world(), run_.sim.time(), run_.sim.steps(), run_.cutLength(), forces_.lastF_c(),
                           forces_.lastF_t());
  }

 private:
  const RunContext& run_;
  const ForceSampler& forces_;
};

}  // namespace chipdem
