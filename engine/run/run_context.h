#pragma once
// What the run loop and its observers share: the scene, the set-up cut (World, numerics,
// geometry, steps), the simulation stepping it and run.h5's writer.
#include "engine/cutting/cutting_setup.h"
#include "engine/io/run_writer.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

struct RunContext {
  const SceneSpec& scene;
  const CuttingSetup& setup;
  const Simulation& sim;
  RunWriter& writer;
  const World& world() const { return setup.world; }
  const CuttingGeometry& geometry() const { return setup.geometry; }
  // Of the tool's reference point, m (0 before it reaches the workpiece).
  double cutLength() const { return cutLengthAt(setup.world.tool.position.x()); }
};

}  // namespace chipdem
