#include "render/color_modes.h"

#include <algorithm>
#include <cmath>

namespace chipdem::render {

Rgb8 ColorMap::operator()(double t) const {
  if (stops.empty()) return {};
  if (!(t > 0)) return stops.front();  // also NaN
  if (t >= 1) return stops.back();
  const double x = t * static_cast<double>(stops.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  const Rgb8& a = stops[i];
  const Rgb8& b = stops[std::min(i + 1, stops.size() - 1)];
  auto mix = [f](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + (v - u) * f));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

namespace {

// Small, fixed maps (stops chosen for this project; perceptually ordered dark -> light).
const ColorMap kHeat{{{0, 0, 4}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9}, {252, 255, 164}}};
const ColorMap kSpeed{{{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
const ColorMap kDiverging{
    {{59, 76, 192}, {141, 176, 254}, {221, 221, 221}, {244, 154, 123}, {180, 4, 38}}};

// Deterministic per-particle noise in [-1, 1] (integer hash of the index: same on every run).
double particleNoise(std::size_t i) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 0x9E3779B1u;
  h ^= h >> 15;
  h *= 0x85EBCA77u;
  h ^= h >> 13;
  h *= 0xC2B2AE3Du;
  h ^= h >> 16;
  return static_cast<double>(h & 0xFFFFu) / 32767.5 - 1.0;
}

std::uint8_t clampByte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

// "Nice" upper bound: 1, 2 or 5 times a power of ten, at least v.
double niceCeil(double v) {
  if (!(v > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

// 99th percentile of |values| (robust against a few outliers).
double robustMaxAbs(std::vector<double> v) {
  if (v.empty()) return 0;
  for (double& x : v) x = std::fabs(x);
  const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

ColorResult scalarColors(const std::vector<double>& values, double lo, double hi,
                         const ColorMap& map, std::string title) {
  ColorResult out;
  out.rgb.resize(values.size());
  const double span = hi > lo ? hi - lo : 1;
  for (std::size_t i = 0; i < values.size(); ++i) out.rgb[i] = map((values[i] - lo) / span);
  out.legend = Legend{std::move(title), lo, hi, map};
  return out;
}

ColorResult cameraColors(const ColorInput& in) {
  const auto& run = in.run;
  const std::size_t n = run.particleCount();
  ColorResult out;
  out.rgb.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool fibre = run.kind[i] == static_cast<std::uint8_t>(io::ParticleKind::kFibre);
    double grey = fibre ? 62.0 : 150.0;          // carbon dark, epoxy lighter
    grey += (fibre ? 9.0 : 14.0) * particleNoise(i);  // surface texture
    const double d = i < in.frame.damage.size() ? in.frame.damage[i] : 0.0;
    grey += 45.0 * std::clamp(d, 0.0, 1.0);     // fresh fracture surfaces catch the light
    // Slight warm tint of epoxy in reflected light; carbon stays neutral.
    out.rgb[i] = fibre ? Rgb8{clampByte(grey), clampByte(grey), clampByte(grey + 3)}
                       : Rgb8{clampByte(grey + 4), clampByte(grey + 2), clampByte(grey - 4)};
  }
  return out;
}

ColorResult materialColors(const ColorInput& in) {
  const auto& run = in.run;
  const std::size_t n = run.particleCount();
  std::vector<std::uint8_t> broken;
  if (in.bonds) broken = brokenInterfaceFlags(*in.bonds, n, in.frame.time_s);
  ColorResult out;
  out.rgb.resize(n);
  const Rgb8 fibre{38, 72, 150}, matrix{226, 196, 128}, clamped{120, 128, 120},
      brokenIf{222, 38, 38};
  for (std::size_t i = 0; i < n; ++i) {
    // Without /bonds (killed run) any damaged particle is shown as broken.
    const bool isBroken = in.bonds ? broken[i] != 0
                                   : (i < in.frame.damage.size() && in.frame.damage[i] > 0);
    if (run.clamped[i]) out.rgb[i] = clamped;
    else if (isBroken) out.rgb[i] = brokenIf;
    else out.rgb[i] = run.kind[i] == 0 ? fibre : matrix;
  }
  return out;
}

ColorResult damageColors(const ColorInput& in) {
  std::vector<double> v(in.frame.damage.begin(), in.frame.damage.end());
  double lo = 0, hi = 1;
  if (in.range) std::tie(lo, hi) = *in.range;
  return scalarColors(v, lo, hi, kHeat, "damage (broken bond share)");
}

ColorResult velocityColors(const ColorInput& in) {
  std::vector<double> v(in.frame.velocity_m_per_s.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = std::hypot(static_cast<double>(in.frame.velocity_m_per_s[i][0]),
                      static_cast<double>(in.frame.velocity_m_per_s[i][1]));
  double lo = 0, hi = 0;
  if (in.range) {
    std::tie(lo, hi) = *in.range;
  } else {
    // Fixed by the cutting speed, so a movie keeps its colours: the chip moves at about v_c.
    const double vc = in.run.geometry.cutting_speed_m_per_s;
    hi = vc > 0 ? niceCeil(2 * vc) : niceCeil(robustMaxAbs(v));
  }
  return scalarColors(v, lo, hi, kSpeed, "speed |v| (m/s)");
}

ColorResult stressColors(const ColorInput& in) {
  std::vector<double> v(in.frame.stress_MPa.begin(), in.frame.stress_MPa.end());
  double lo, hi;
  if (in.range) {
    std::tie(lo, hi) = *in.range;
  } else {
    hi = niceCeil(robustMaxAbs(v));
    lo = -hi;
  }
  return scalarColors(v, lo, hi, kDiverging, "bond stress (MPa)");
}

SceneStyle cameraStyle() {
  SceneStyle s;
  // Back-lit scene: bright background, the tool a near-black silhouette.
  s.background[0] = s.background[1] = s.background[2] = 0.86;
  s.tool[0] = s.tool[1] = s.tool[2] = 0.07;
  s.text[0] = s.text[1] = s.text[2] = 0.0;
  s.text_box[0] = s.text_box[1] = s.text_box[2] = 1.0;
  s.splat_radius_scale = 1.12;
  s.shading = 0.28;
  return s;
}

SceneStyle falseColorStyle() {
  SceneStyle s;
  s.background[0] = 0.10; s.background[1] = 0.11; s.background[2] = 0.13;
  s.tool[0] = 0.72; s.tool[1] = 0.74; s.tool[2] = 0.78;
  return s;
}

}  // namespace

std::vector<std::uint8_t> brokenInterfaceFlags(const io::BondTable& bonds, std::size_t particles,
                                               double time_s) {
  std::vector<std::uint8_t> flag(particles, 0);
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.type[k] != static_cast<std::uint8_t>(io::BondType::kInterface)) continue;
    const double tb = bonds.broken_time_s[k];
    if (std::isnan(tb) || tb > time_s) continue;
    const auto i = static_cast<std::size_t>(bonds.i[k]);
    const auto j = static_cast<std::size_t>(bonds.j[k]);
    if (i < particles) flag[i] = 1;
    if (j < particles) flag[j] = 1;
  }
  return flag;
}

const std::vector<ColorMode>& colorModes() {
  static const std::vector<ColorMode> modes = {
      {"camera",
       "grey tones of a high-speed camera image of carbon/epoxy: fibres dark, matrix lighter",
       false, cameraStyle(), cameraColors},
      {"material",
       "fibre (blue), matrix (sand), clamped (grey), broken fibre-matrix interface (red)", false,
       falseColorStyle(), materialColors},
      {"damage", "share of each particle's initial bonds that are broken, 0..1", true,
       falseColorStyle(), damageColors},
      {"velocity", "particle speed |v| in m/s (scale 0..2 v_c)", true, falseColorStyle(),
       velocityColors},
      {"stress",
       "largest normal stress among the particle's intact bonds in MPa (stress_MPa; blue "
       "compression, red tension)",
       true, falseColorStyle(), stressColors},
  };
  return modes;
}

const ColorMode* findColorMode(const std::string& name) {
  for (const auto& m : colorModes())
    if (m.name == name) return &m;
  return nullptr;
}

std::string colorModeNames() {
  std::string s;
  for (const auto& m : colorModes()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

}  // namespace chipdem::render
