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

// The q-quantile of |values| over the discs in view (all discs when none is): a few fast or
// highly loaded discs do not set the range of the rest.
double robustMaxAbs(const std::vector<double>& values, const ColorInput& in, double q = 0.99) {
  std::vector<double> v;
  v.reserve(values.size());
  const auto& pos = in.frame.position_m;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    if (i < pos.size() && !in.view.contains(pos[i][0] * 1e6, pos[i][1] * 1e6)) continue;
    v.push_back(std::fabs(values[i]));
  }
  if (v.empty())
    for (double x : values)
      if (std::isfinite(x)) v.push_back(std::fabs(x));
  if (v.empty()) return 0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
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

Rgb8 grey(double v) { return {clampByte(v), clampByte(v), clampByte(v)}; }

// Camera grey levels: carbon fibres on a polished face reflect more than the epoxy between
// them, so they are the bright strands; the dark background shows through cracks.
constexpr double kFibreGrey = 205, kMatrixGrey = 86;

ColorResult cameraColors(const ColorInput& in) {
  const auto& run = in.run;
  const std::size_t n = run.particleCount();
  ColorResult out;
  out.rgb.resize(n);
  out.continuum.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool fibre = run.kind[i] == static_cast<std::uint8_t>(io::ParticleKind::kFibre);
    const double d = i < in.frame.damage.size() ? std::clamp(double(in.frame.damage[i]), 0.0, 1.0) : 0.0;
    // Surface texture, and fresh fracture surfaces of the matrix catching a little more light.
    const double matrix = kMatrixGrey + 9.0 * particleNoise(i) + 22.0 * d;
    const double own = fibre ? kFibreGrey + 16.0 * particleNoise(i) : matrix;
    out.rgb[i] = grey(own);
    // The continuum between fibres: matrix, lightened a little at fibre corners so the fibre
    // rows read as bands even where a strand has broken.
    out.continuum[i] = grey(fibre ? matrix + 0.22 * (own - matrix) : matrix);
  }
  return out;
}

const Rgb8 kFibreColor{38, 72, 150}, kMatrixColor{226, 196, 128}, kClampedColor{64, 68, 64},
    kBrokenInterfaceColor{222, 38, 38};

ColorResult materialColors(const ColorInput& in) {
  const auto& run = in.run;
  const std::size_t n = run.particleCount();
  std::vector<std::uint8_t> broken;
  if (in.bonds) broken = brokenInterfaceFlags(*in.bonds, n, in.frame.time_s);
  ColorResult out;
  out.rgb.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Without /bonds (killed run) any damaged particle is shown as broken.
    const bool isBroken = in.bonds ? broken[i] != 0
                                   : (i < in.frame.damage.size() && in.frame.damage[i] > 0);
    if (run.clamped[i]) out.rgb[i] = kClampedColor;
    else if (isBroken) out.rgb[i] = kBrokenInterfaceColor;
    else out.rgb[i] = run.kind[i] == 0 ? kFibreColor : kMatrixColor;
  }
  out.key = {{"fibre", kFibreColor},
             {"matrix", kMatrixColor},
             {in.bonds ? "broken interface" : "damaged", kBrokenInterfaceColor},
             {"clamped", kClampedColor}};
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
    // To the 99th percentile of the discs in view: the few fastest saturate, the chip does not.
    const double p99 = robustMaxAbs(v, in);
    const double vc = in.run.geometry.cutting_speed_m_per_s;
    hi = niceCeil(p99 > 0 ? p99 : (vc > 0 ? vc : 1));
  }
  return scalarColors(v, lo, hi, kSpeed, "speed |v| (m/s)");
}

ColorResult stressColors(const ColorInput& in) {
  std::vector<double> v(in.frame.stress_MPa.begin(), in.frame.stress_MPa.end());
  double lo, hi;
  if (in.range) {
    std::tie(lo, hi) = *in.range;
  } else {
    hi = niceCeil(robustMaxAbs(v, in));
    lo = -hi;
  }
  return scalarColors(v, lo, hi, kDiverging, "bond stress (MPa)");
}

SceneStyle cameraStyle() {
  SceneStyle s;
  // Reflected light: the polished face bright, the air and the cracks dark.
  s.background[0] = s.background[1] = s.background[2] = 0.035;
  s.tool[0] = s.tool[1] = s.tool[2] = 0.6;
  s.text[0] = s.text[1] = s.text[2] = 1.0;
  s.text_box[0] = s.text_box[1] = s.text_box[2] = 0.0;
  s.splat_radius_scale = 0.86;  // behind the continuum: where bonds broke, gaps show
  s.shading = 0.0;
  s.bonded_continuum = true;
  return s;
}

// A mid grey: darker than the light end of every map and lighter than the dark end, and far in
// hue from the middle (kMinBackgroundContrast, tested for every mode).
SceneStyle falseColorStyle() {
  SceneStyle s;
  s.background[0] = s.background[1] = s.background[2] = 0.45;
  s.tool[0] = s.tool[1] = s.tool[2] = 0.85;
  s.text[0] = s.text[1] = s.text[2] = 1.0;
  s.text_box[0] = s.text_box[1] = s.text_box[2] = 0.0;
  return s;
}

std::vector<Rgb8> sampled(const ColorMap& map) {
  std::vector<Rgb8> out;
  for (int k = 0; k <= 64; ++k) out.push_back(map(k / 64.0));
  return out;
}

}  // namespace

double rgbDistance(const Rgb8& a, const Rgb8& b) {
  const double dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return std::sqrt(dr * dr + dg * dg + db * db);
}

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
       "a high-speed camera image of the polished side face: fibres bright strands along their "
       "intact fibre bonds, matrix darker, cracks dark, the tool a lit insert; motion blur over "
       "the exposure (key: scale bar, frame rate, exposure)",
       false, cameraStyle(), cameraColors,
       {grey(kMatrixGrey - 9), grey(kMatrixGrey + 31), grey(kFibreGrey - 16), grey(kFibreGrey + 16)}},
      {"material",
       "fibre (blue), matrix (sand), clamped (dark grey), broken fibre-matrix interface (red) (key)",
       false, falseColorStyle(), materialColors,
       {kFibreColor, kMatrixColor, kClampedColor, kBrokenInterfaceColor}},
      {"damage", "share of each particle's initial bonds that are broken, 0..1", true,
       falseColorStyle(), damageColors, sampled(kHeat)},
      {"velocity", "particle speed |v| in m/s, 0 to the 99th percentile of the discs in view", true,
       falseColorStyle(), velocityColors, sampled(kSpeed)},
      {"stress",
       "largest normal stress among the particle's intact bonds in MPa (stress_MPa; blue "
       "compression, red tension; symmetric to the 99th percentile of |stress| in view)",
       true, falseColorStyle(), stressColors, sampled(kDiverging)},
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
