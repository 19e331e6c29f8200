#pragma once
// Helpers shared by the render tests: image comparison against baselines, output folders, and a
// run.h5 writer (HDF5 C API, following docs/run-h5-format.md) for reader and command tests.
#include <string>

#include <vtkSmartPointer.h>

#include "render/synthetic_state.h"

class vtkImageData;

namespace chipdem::render::testing {

// Largest vtkImageDifference thresholded error accepted as "the same image". Identical rendering
// gives 0; a different GL driver's antialiasing gives a little; one particle moved by a few
// diameters gives well above it (see ImageCompare.DetectsOneMovedParticle).
inline constexpr double kImageDiffThreshold = 0.5;

std::string outputDir();  // created on first use

// Deletes a (per-process) scratch file when the test program ends.
struct RemoveAtExit {
  std::string path;
  ~RemoveAtExit();
};
bool regenerateBaselines();  // env CHIPDEM_REGENERATE_BASELINES=1

struct ImageComparison {
  bool same = false;
  double error = 0;
  std::string message;  // names the files written on failure
};

// Thresholded error between two images (vtkImageDifference).
double imageError(vtkImageData* a, vtkImageData* b, vtkSmartPointer<vtkImageData>* diff = nullptr);

// Compares `image` with tests/baselines/<name>.png (or rewrites it when regenerating). On failure
// writes <out>/<name>.rendered.png and <out>/<name>.diff.png and names them in the message.
ImageComparison compareWithBaseline(vtkImageData* image, const std::string& name);

// The deterministic test scene: ~3.4k discs, mid-cut.
const SyntheticRun& testScene();

// Writes a run.h5 holding `frames` copies of the scene's frame (tool advancing), forces, a tool
// contour, bonds and a completed summary.
void writeRunFile(const std::string& path, const SyntheticRun& scene, int frames);

}  // namespace chipdem::render::testing
