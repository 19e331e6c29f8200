#pragma once
// Turns a validated SceneSpec into a ready-to-step cutting World (SI units), with the derived
// quantities a run needs: the time step, the number of steps, and the geometry for output.
#include <string>

#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

struct CuttingGeometry {
  double workpiece_width = 0, workpiece_height = 0;  // m
  double machined_surface_y = 0;                      // m
  double depth_of_cut = 0, cut_length = 0;            // m
  double disc_diameter = 0, thickness = 0;            // m
  double tool_start_x = 0;                            // m, tool reference point at t = 0
  double cutting_speed = 0;                           // m/s
  double steady_state_from_cut = 0;                   // m of cut length
};

struct CuttingSetup {
  World world;
  SimulationParams params;
  CriticalStep critical;
  CuttingGeometry geometry;
  long total_steps = 0;
};

// Builds the specimen, the tool and the numerics from the scene. Throws SceneError-free
// std::invalid_argument only for combinations the validator cannot see (e.g. no particles).
CuttingSetup buildCuttingSetup(const SceneSpec& scene);

// Bond sections, damping and contact laws of the scene's material onto a built lattice
// (particles and bonds present, thickness set); finalises the bonds.
void applyMaterial(const SceneSpec& scene, World& world);

// The domain of the run (engine/integrator/domain.h): the discs at t = 0 and the tool at its start
// and end, grown by the cut length plus the depth of cut.
Domain cuttingDomain(const CuttingSetup& setup);

// Cut length achieved with the tool reference point at x (0 before it reaches the workpiece).
inline double cutLengthAt(double tool_x) { return tool_x > 0 ? tool_x : 0.0; }

}  // namespace chipdem
