#include "render/frame_renderer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <filesystem>
#include <fstream>

#include "render/camera_look.h"
#include "render/frame_geometry.h"
#include "render/headless_context.h"
#include "render/overlays.h"

namespace chipdem::render {

namespace {

// Fragment code for vtkPointGaussianMapper: a disc of radius 1 (x the scale array) shaded like
// a sphere lit from the upper left, so each particle reads as a small bead in the image.
// offsetVCVSOutput is the fragment's offset from the splat centre in units of the radius.
// `shading` in [0, 1] sets how deep the shading goes (0: flat discs).
std::string sphereSplatShader(double shading) {
  char k[64];
  std::snprintf(k, sizeof k, "%.4f", shading);
  return std::string("//VTK::Color::Impl\n"
                     "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                     "if (r2 > 1.0) { discard; }\n"
                     "vec3 sphereN = vec3(offsetVCVSOutput.xy, sqrt(1.0 - r2));\n"
                     "vec3 lightDir = normalize(vec3(-0.45, 0.55, 0.70));\n"
                     "float lambert = max(dot(sphereN, lightDir), 0.0);\n"
                     "float shade = 1.0 - ") +
         k + " + " + k +
         " * lambert;\n"
         "diffuseColor *= shade;\n"
         "ambientColor *= shade;\n";
}

}  // namespace

void validateCameraOptions(const CameraOptions& c) {
  auto num = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  if (!(c.frame_rate_per_s > 0) || !std::isfinite(c.frame_rate_per_s))
    throw RenderInputError("--camera-fps " + num(c.frame_rate_per_s) +
                           " is not a frame rate: give a positive number of frames per second, e.g. 100000");
  if (!(c.exposure_s >= 0) || !std::isfinite(c.exposure_s))
    throw RenderInputError("--exposure-us " + num(c.exposure_s * 1e6) +
                           " is not an exposure: give 0 (sharp) or a positive time in microseconds");
  if (c.exposure_s > 1.0 / c.frame_rate_per_s * (1 + 1e-9))
    throw RenderInputError("--exposure-us " + num(c.exposure_s * 1e6) + " is longer than the frame interval " +
                           num(1e6 / c.frame_rate_per_s) + " us at --camera-fps " + num(c.frame_rate_per_s) +
                           ": give at most " + num(1e6 / c.frame_rate_per_s) + " us or a lower frame rate");
  if (!(c.sensor_noise >= 0 && c.sensor_noise <= 128))
    throw RenderInputError("--sensor-noise " + num(c.sensor_noise) +
                           " is out of range: give 0 (off) to 128 grey levels (standard deviation)");
  if (!(c.vignetting >= 0 && c.vignetting <= 1))
    throw RenderInputError("--vignetting " + num(c.vignetting) +
                           " is out of range: give 0 (off) to 1 (black corners)");
  if (c.max_subframes < 1) throw RenderInputError("max_subframes must be at least 1");
}

std::string cameraKeyText(const CameraOptions& c) {
  // Frame rate with thin groups of three digits ("100 000"), exposure in us.
  std::string fps = std::to_string(static_cast<long long>(std::llround(c.frame_rate_per_s)));
  for (int k = static_cast<int>(fps.size()) - 3; k > 0; k -= 3) fps.insert(static_cast<std::size_t>(k), " ");
  char exposure[64];
  std::snprintf(exposure, sizeof exposure, "%g", c.exposure_s * 1e6);
  return fps + " frames/s, exposure " + exposure + " \xC2\xB5s";
}

namespace {

// Deterministic value in [0, 1) from a seed and two integers.
double hash01(std::uint32_t seed, std::uint32_t a, std::uint32_t b) {
  std::uint32_t h = seed * 0x9E3779B1u ^ a * 0x85EBCA77u ^ b * 0xC2B2AE3Du;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return static_cast<double>(h) / 4294967296.0;
}

// The sensor's look on the averaged exposure: vignetting (cos^4-like fall-off to the corners)
// and Gaussian noise (sum of four uniforms), seeded by the frame index.
void applySensor(std::vector<float>& rgb, int w, int h, const CameraOptions& c, int frame_index) {
  if (c.vignetting <= 0 && c.sensor_noise <= 0) return;
  const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1), r2max = cx * cx + cy * cy;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t p = (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
      double gain = 1;
      if (c.vignetting > 0) {
        const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2max;
        gain = 1 - c.vignetting * r2 * r2;
      }
      double noise = 0;
      if (c.sensor_noise > 0) {
        const auto px = static_cast<std::uint32_t>(y * w + x);
        double u = 0;
        for (std::uint32_t k = 0; k < 4; ++k) u += hash01(c.noise_seed + k * 7919u, px, static_cast<std::uint32_t>(frame_index));
        noise = (u - 2.0) * std::sqrt(3.0) * c.sensor_noise;
      }
      // Monochrome sensor: one noise value for the three channels.
      for (int k = 0; k < 3; ++k) rgb[p + static_cast<std::size_t>(k)] = static_cast<float>(rgb[p + static_cast<std::size_t>(k)] * gain + noise);
    }
}

vtkSmartPointer<vtkActor> colourActor(vtkPolyDataMapper* mapper) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

}  // namespace

struct FrameRenderer::Impl {
  RenderOptions opt;
  const ColorMode* mode = nullptr;
  const io::BondTable* bonds = nullptr;
  OffscreenWindow window;
  vtkSmartPointer<vtkRenderer> ren = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkPolyData> particles;
  vtkSmartPointer<vtkPointGaussianMapper> splats = vtkSmartPointer<vtkPointGaussianMapper>::New();
  vtkSmartPointer<vtkActor> particleActor = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPolyDataMapper> toolMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkActor> toolActor = vtkSmartPointer<vtkActor>::New();
  std::unique_ptr<Overlays> overlays;
  vtkSmartPointer<vtkTextActor> label;
  // The camera mode's continuum (render/camera_look.h).
  std::optional<BondNetwork> network;
  const io::BondTable* network_of = nullptr;
  std::size_t network_particles = 0;
  CameraGeometry camera;
  vtkSmartPointer<vtkPolyDataMapper> continuumMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkPolyDataMapper> strandMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkPointGaussianMapper> nodeMapper = vtkSmartPointer<vtkPointGaussianMapper>::New();
  vtkSmartPointer<vtkPolyDataMapper> toolFaceMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkActor> continuumActor, strandActor, toolFaceActor;
  vtkSmartPointer<vtkActor> nodeActor = vtkSmartPointer<vtkActor>::New();
  ViewWindow last_view;
  int last_subframes = 1;

  explicit Impl(const RenderOptions& o) : opt(o), window(o.width_px, o.height_px) {}
};

static RenderOptions validated(const RenderOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0)
    throw RenderInputError("image size must be positive, got " + std::to_string(o.width_px) +
                           "x" + std::to_string(o.height_px));
  if (o.width_px > 16384 || o.height_px > 16384)
    throw RenderInputError("image size " + std::to_string(o.width_px) + "x" +
                           std::to_string(o.height_px) + " is too large (at most 16384x16384)");
  if (!findColorMode(o.color_mode))
    throw RenderInputError("unknown colour mode \"" + o.color_mode +
                           "\"; valid modes: " + colorModeNames());
  validateCameraOptions(o.camera);
  return o;
}

FrameRenderer::FrameRenderer(const RenderOptions& options)
    : impl_(std::make_unique<Impl>(validated(options))) {
  Impl& m = *impl_;
  m.mode = findColorMode(m.opt.color_mode);
  m.window.window()->AddRenderer(m.ren);
  m.ren->SetBackground(m.mode->style.background[0], m.mode->style.background[1],
                       m.mode->style.background[2]);

  m.splats->SetScaleArray(kRadiusArrayName);
  m.splats->SetScaleFactor(m.mode->style.splat_radius_scale);
  m.splats->SetTriangleScale(1.0);  // the shader draws a disc of radius 1 x scale
  m.splats->SetSplatShaderCode(sphereSplatShader(m.mode->style.shading).c_str());
  m.splats->EmissiveOff();
  m.splats->SetColorModeToDirectScalars();
  m.splats->ScalarVisibilityOn();
  m.particleActor->SetMapper(m.splats);
  m.particleActor->GetProperty()->SetAmbient(1.0);
  m.particleActor->GetProperty()->SetDiffuse(0.0);
  m.particleActor->GetProperty()->SetSpecular(0.0);
  m.ren->AddActor(m.particleActor);

  if (m.mode->style.bonded_continuum) {
    m.particleActor->SetPosition(0, 0, -1);  // behind the continuum: its gaps are the cracks
    m.continuumActor = colourActor(m.continuumMapper);
    m.strandActor = colourActor(m.strandMapper);
    m.nodeMapper->SetScaleArray(kRadiusArrayName);
    m.nodeMapper->SetScaleFactor(1.0);
    m.nodeMapper->SetTriangleScale(1.0);
    m.nodeMapper->SetSplatShaderCode(sphereSplatShader(0.0).c_str());
    m.nodeMapper->EmissiveOff();
    m.nodeMapper->SetColorModeToDirectScalars();
    m.nodeMapper->ScalarVisibilityOn();
    m.nodeActor->SetMapper(m.nodeMapper);
    m.nodeActor->GetProperty()->SetAmbient(1.0);
    m.nodeActor->GetProperty()->SetDiffuse(0.0);
    m.nodeActor->GetProperty()->SetSpecular(0.0);
    for (vtkActor* a : {m.continuumActor.Get(), m.strandActor.Get(), m.nodeActor.Get()}) {
      a->SetVisibility(false);
      m.ren->AddActor(a);
    }
    m.toolFaceActor = colourActor(m.toolFaceMapper);
    m.toolFaceActor->SetVisibility(false);
    m.toolMapper->SetColorModeToDirectScalars();
    m.toolMapper->ScalarVisibilityOn();
  } else {
    m.toolMapper->ScalarVisibilityOff();
  }

  m.toolActor->SetMapper(m.toolMapper);
  m.toolActor->GetProperty()->SetLighting(false);
  m.toolActor->GetProperty()->SetColor(m.mode->style.tool[0], m.mode->style.tool[1],
                                       m.mode->style.tool[2]);
  m.ren->AddActor(m.toolActor);
  if (m.toolFaceActor) m.ren->AddActor(m.toolFaceActor);

  vtkCamera* cam = m.ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetViewUp(0, 1, 0);
  if (m.opt.overlays) m.overlays = std::make_unique<Overlays>(m.ren);
  if (!m.opt.label.empty()) {
    // White on red, centred, below the time and force lines: no colour mode hides it.
    m.label = vtkSmartPointer<vtkTextActor>::New();
    m.label->SetInput((" " + m.opt.label + " ").c_str());
    vtkTextProperty* p = m.label->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetFontSize(std::max(9, m.opt.height_px / 24));
    p->SetBold(true);
    p->SetColor(1.0, 1.0, 1.0);
    p->SetBackgroundColor(0.75, 0.05, 0.05);
    p->SetBackgroundOpacity(0.85);
    p->SetJustificationToCentered();
    p->SetVerticalJustificationToTop();
    m.label->SetDisplayPosition(m.opt.width_px / 2, m.opt.height_px - std::max(4, m.opt.height_px / 60) -
                                                        std::max(9, m.opt.height_px / 28) * 3 / 2);
    m.ren->AddActor2D(m.label);
  }
}

FrameRenderer::~FrameRenderer() = default;

const RenderOptions& FrameRenderer::options() const { return impl_->opt; }
void FrameRenderer::setBonds(const io::BondTable* bonds) { impl_->bonds = bonds; }
const ViewWindow& FrameRenderer::lastView() const { return impl_->last_view; }
int FrameRenderer::lastSubframes() const { return impl_->last_subframes; }

vtkSmartPointer<vtkImageData> FrameRenderer::render(const io::RunStatic& run,
                                                    const io::FrameState& frame) {
  Impl& m = *impl_;
  if (run.particleCount() == 0) throw RenderInputError("the run has no particles");
  if (frame.position_m.size() != run.particleCount())
    throw RenderInputError("frame " + std::to_string(frame.index) + " has " +
                           std::to_string(frame.position_m.size()) + " positions for " +
                           std::to_string(run.particleCount()) + " particles");
  const double aspect = double(m.opt.width_px) / m.opt.height_px;
  const ViewWindow view = frameCuttingZone(run.geometry, frame.tool_position_m, aspect, m.opt.framing);
  m.last_view = view;
  ViewBox inView{view.centre_x_um - view.width_um / 2, view.centre_y_um - view.height_um / 2,
                 view.centre_x_um + view.width_um / 2, view.centre_y_um + view.height_um / 2};
  ColorInput in{run, frame, m.bonds, m.opt.scalar_range, inView};
  ColorResult colors = m.mode->colorize(in);

  // The camera mode: the bonded continuum (when the run has bonds) and the exposure's blur.
  const bool camera = m.mode->style.bonded_continuum;
  const bool continuum = camera && m.bonds && m.bonds->size() > 0 && !colors.continuum.empty();
  if (continuum && (m.network_of != m.bonds || m.network_particles != run.particleCount())) {
    m.network = buildBondNetwork(*m.bonds, run.particleCount());
    m.network_of = m.bonds;
    m.network_particles = run.particleCount();
  }
  if (camera) {
    // Without bonds the discs alone, drawn a little larger so they read as a surface.
    m.splats->SetScaleFactor(continuum ? m.mode->style.splat_radius_scale : 1.05);
    for (vtkActor* a : {m.continuumActor.Get(), m.strandActor.Get(), m.nodeActor.Get()}) a->SetVisibility(continuum);
  }
  const double umPerPx = view.width_um / m.opt.width_px;
  const double margin = 3 * run.geometry.disc_diameter_m * kMetresToRenderUnits + 2 * umPerPx;
  const ViewBox build{inView.x0 - margin, inView.y0 - margin, inView.x1 + margin, inView.y1 + margin};
  int subframes = 1;
  const double exposure = camera ? m.opt.camera.exposure_s : 0.0;
  if (exposure > 0 && frame.velocity_m_per_s.size() == run.particleCount()) {
    // Enough sub-frames that no copy of a disc lies more than 3 px from the next (a disc is 8 to
    // 12 px across at the default framing, so the copies overlap into a streak).
    double fastest = std::max(0.0, run.geometry.cutting_speed_m_per_s);
    for (std::size_t i = 0; i < run.particleCount(); ++i) {
      const auto& p = frame.position_m[i];
      if (!build.contains(p[0] * kMetresToRenderUnits, p[1] * kMetresToRenderUnits)) continue;
      const auto& v = frame.velocity_m_per_s[i];
      const double speed = std::hypot(static_cast<double>(v[0]), static_cast<double>(v[1]));
      if (std::isfinite(speed)) fastest = std::max(fastest, speed);
    }
    const double travel_px = fastest * exposure * kMetresToRenderUnits / umPerPx;
    subframes = std::clamp(static_cast<int>(std::ceil(travel_px / 3.0)), 1, m.opt.camera.max_subframes);
  }
  m.last_subframes = subframes;

  vtkCamera* cam = m.ren->GetActiveCamera();
  cam->SetFocalPoint(view.centre_x_um, view.centre_y_um, 0);
  cam->SetPosition(view.centre_x_um, view.centre_y_um, 1000);
  cam->SetParallelScale(view.height_um / 2);
  cam->SetClippingRange(900, 1100);
  if (m.overlays)
    m.overlays->update(frame, view, m.opt.width_px, m.opt.height_px, *m.mode, colors,
                       camera ? cameraKeyText(m.opt.camera) : std::string());

  io::FrameState shifted;
  std::vector<float> sum;
  vtkSmartPointer<vtkImageData> image;
  for (int k = 0; k < subframes; ++k) {
    // The sub-frame's time within the exposure, centred on the stored frame.
    const double shift = subframes > 1 ? exposure * ((k + 0.5) / subframes - 0.5) : 0.0;
    const io::FrameState* at = &frame;
    if (shift != 0) {
      shifted.position_m = frame.position_m;
      for (std::size_t i = 0; i < shifted.position_m.size(); ++i) {
        shifted.position_m[i][0] += frame.velocity_m_per_s[i][0] * shift;
        shifted.position_m[i][1] += frame.velocity_m_per_s[i][1] * shift;
      }
      shifted.index = frame.index;
      at = &shifted;
    }
    m.particles = particlesToPolyData(run, *at, colors.rgb, m.particles);
    m.splats->SetInputData(m.particles);
    if (continuum) {
      buildCameraGeometry(run, frame, *m.network, colors.rgb, colors.continuum, shift, build, m.camera);
      m.continuumMapper->SetInputData(m.camera.continuum);
      m.strandMapper->SetInputData(m.camera.strands);
      m.nodeMapper->SetInputData(m.camera.nodes);
    }
    // The tool moves at the cutting speed along +x.
    const io::Vec2d toolAt{frame.tool_position_m[0] + run.geometry.cutting_speed_m_per_s * shift,
                           frame.tool_position_m[1]};
    if (run.tool_outline_m.size() >= 3) {
      if (camera) {
        const LitTool tool = litToolGeometry(run.tool_outline_m, toolAt, 1.0, 2.5 * umPerPx);
        m.toolMapper->SetInputData(tool.body);
        m.toolFaceMapper->SetInputData(tool.faces);
        m.toolFaceActor->SetVisibility(true);
      } else {
        m.toolMapper->SetInputData(toolSilhouette(run.tool_outline_m, toolAt, 1.0));
      }
      m.toolActor->SetVisibility(true);
    } else {
      m.toolActor->SetVisibility(false);
      if (m.toolFaceActor) m.toolFaceActor->SetVisibility(false);
    }
    image = m.window.renderToImage();
    const bool sensor = camera && (m.opt.camera.vignetting > 0 || m.opt.camera.sensor_noise > 0);
    if (subframes == 1 && !sensor) return image;
    const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
    const std::size_t count = static_cast<std::size_t>(m.opt.width_px) * static_cast<std::size_t>(m.opt.height_px) * 3;
    if (sum.empty()) sum.assign(count, 0.f);
    for (std::size_t q = 0; q < count; ++q) sum[q] += px[q];
  }
  for (float& v : sum) v /= static_cast<float>(subframes);
  if (camera) applySensor(sum, m.opt.width_px, m.opt.height_px, m.opt.camera, frame.index);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (std::size_t q = 0; q < sum.size(); ++q)
    out[q] = static_cast<unsigned char>(std::clamp(std::lround(sum[q]), 0L, 255L));
  image->Modified();
  return image;
}

// Into PATH.partial, renamed to PATH when whole: a killed process leaves no truncated PNG.
void writePng(vtkImageData* image, const std::string& path) {
  const std::string partial = path + ".partial";
  {
    // vtkPNGWriter only warns on failure: check we can create the file first.
    std::ofstream probe(partial, std::ios::binary | std::ios::trunc);
    if (!probe) throw std::runtime_error(path + ": cannot write PNG (folder missing or not writable)");
  }
  auto w = vtkSmartPointer<vtkPNGWriter>::New();
  w->SetFileName(partial.c_str());
  w->SetInputData(image);
  w->Write();
  std::error_code ec;
  if (w->GetErrorCode() != 0) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error(path + ": writing PNG failed");
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(partial, ec);
    throw std::runtime_error(path + ": writing PNG failed (" + why + ")");
  }
}

std::string frameFileName(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06d.png", k);
  return buf;
}

}  // namespace chipdem::render
