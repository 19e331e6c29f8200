#pragma once
// The colour-mode registry: how particles are coloured in a frame. Each mode has a name (the
// `--color` value), a one-line description, whether it shows a legend, and a function giving
// one RGB colour per particle. No VTK in here: modes are plain functions of the frame data.
//
//   camera    grey tones like a high-speed camera image of carbon/epoxy: fibres dark, matrix
//             lighter, a slight deterministic per-particle texture; no legend
//   material  fibre, matrix, clamped and broken-interface particles in distinct colours
//   damage    share of the particle's initial bonds that are broken, 0..1 (legend)
//   velocity  speed |v| in m/s (legend)
//   stress    largest bond normal stress of the particle, stress_MPa, diverging about 0 (legend)
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/run_reader.h"

namespace chipdem::render {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8& o) const { return r == o.r && g == o.g && b == o.b; }
};

// A continuous colour map on [0, 1], piecewise linear through evenly spaced stops.
struct ColorMap {
  std::vector<Rgb8> stops;
  Rgb8 operator()(double t01) const;
};

// Scalar bar for quantitative modes.
struct Legend {
  std::string title;  // with units, e.g. "speed (m/s)"
  double min = 0, max = 1;
  ColorMap map;
};

// What a mode needs to colour a frame. `bonds` may be null (killed runs have no /bonds).
struct ColorInput {
  const io::RunStatic& run;
  const io::FrameState& frame;
  const io::BondTable* bonds = nullptr;
  // Optional fixed range for quantitative modes (keeps a movie's colours steady); else automatic.
  std::optional<std::pair<double, double>> range;
};

struct ColorResult {
  std::vector<Rgb8> rgb;  // one per particle
  std::optional<Legend> legend;
};

// Colours of the rest of the picture, chosen per mode for contrast.
struct SceneStyle {
  double background[3] = {0, 0, 0};
  double tool[3] = {0.5, 0.5, 0.5};
  double text[3] = {1, 1, 1};
  double text_box[3] = {0, 0, 0};
  // Drawn disc radius relative to the particle radius (> 1 closes the gaps of the packing, so
  // the material reads as a continuous surface, as in a camera image).
  double splat_radius_scale = 1.0;
  // Depth of the sphere shading: 0 flat discs, 1 fully shaded beads.
  double shading = 0.5;
};

struct ColorMode {
  std::string name;
  std::string description;
  bool has_legend = false;
  SceneStyle style;
  std::function<ColorResult(const ColorInput&)> colorize;
};

// All modes, in the order `--list-colors` prints them; "camera" first (the default).
const std::vector<ColorMode>& colorModes();
// nullptr when unknown.
const ColorMode* findColorMode(const std::string& name);
// "camera, material, damage, velocity, stress".
std::string colorModeNames();

// Per-particle flag: 1 when one of its interface bonds has broken by the frame's time.
std::vector<std::uint8_t> brokenInterfaceFlags(const io::BondTable& bonds, std::size_t particles,
                                               double time_s);

}  // namespace chipdem::render
