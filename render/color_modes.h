#pragma once
// The colour-mode registry: how particles are coloured in a frame. Each mode has a name (the
// `--color` value), a one-line description, whether it shows a legend, and a function giving
// one RGB colour per particle. No VTK in here: modes are plain functions of the frame data.
//
//   camera    a high-speed camera image of the polished side face: fibres bright strands along
//             their intact fibre bonds, matrix a darker continuum, cracks dark (render/camera_look.h);
//             key: scale bar, frame rate, exposure
//   material  fibre, matrix, clamped and broken-interface particles in distinct colours (key)
//   damage    share of the particle's initial bonds that are broken, 0..1 (colour bar)
//   velocity  speed |v| in m/s, 0 to the 99th percentile of the discs in view (colour bar)
//   stress    largest bond normal stress of the particle, stress_MPa, diverging about 0,
//             symmetric to the 99th percentile of |stress| in view (colour bar)
// Every colour of a mode's map stays at least kMinBackgroundContrast (RGB distance) from its
// background (tested).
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

// A window in render units (um): the discs in view. Colour ranges come from them, and the
// camera mode builds no geometry outside it.
struct ViewBox {
  double x0 = -1e300, y0 = -1e300, x1 = 1e300, y1 = 1e300;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// Smallest RGB distance between a mode's background and any colour its discs can take.
inline constexpr double kMinBackgroundContrast = 60.0;
double rgbDistance(const Rgb8& a, const Rgb8& b);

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
  // The window in view (um); automatic ranges are percentiles of the discs inside it.
  ViewBox view;
};

// One entry of a discrete key (the material mode's colours).
struct KeyEntry {
  std::string label;
  Rgb8 color;
};

struct ColorResult {
  std::vector<Rgb8> rgb;  // one per particle
  std::optional<Legend> legend;
  std::vector<KeyEntry> key;     // discrete key (empty: none)
  std::vector<Rgb8> continuum;   // bonded-continuum modes: the matrix's colour per particle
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
  // Drawn as the camera's continuum (render/camera_look.h): filled bonded triangles, fibre
  // strands, a lit tool; needs the run's bonds (without them: the discs alone).
  bool bonded_continuum = false;
};

struct ColorMode {
  std::string name;
  std::string description;
  bool has_legend = false;  // a colour bar (quantitative modes)
  SceneStyle style;
  std::function<ColorResult(const ColorInput&)> colorize;
  // The colours its discs can take (its map sampled, or its palette), for the contrast check.
  std::vector<Rgb8> palette;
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
