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
#include <cstdio>
#include <filesystem>
#include <fstream>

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

  m.toolActor->SetMapper(m.toolMapper);
  m.toolActor->GetProperty()->SetLighting(false);
  m.toolActor->GetProperty()->SetColor(m.mode->style.tool[0], m.mode->style.tool[1],
                                       m.mode->style.tool[2]);
  m.ren->AddActor(m.toolActor);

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

vtkSmartPointer<vtkImageData> FrameRenderer::render(const io::RunStatic& run,
                                                    const io::FrameState& frame) {
  Impl& m = *impl_;
  if (run.particleCount() == 0) throw RenderInputError("the run has no particles");
  if (frame.position_m.size() != run.particleCount())
    throw RenderInputError("frame " + std::to_string(frame.index) + " has " +
                           std::to_string(frame.position_m.size()) + " positions for " +
                           std::to_string(run.particleCount()) + " particles");
  ColorInput in{run, frame, m.bonds, m.opt.scalar_range};
  ColorResult colors = m.mode->colorize(in);
  m.particles = particlesToPolyData(run, frame, colors.rgb, m.particles);
  m.splats->SetInputData(m.particles);

  if (run.tool_outline_m.size() >= 3) {
    m.toolMapper->SetInputData(toolSilhouette(run.tool_outline_m, frame.tool_position_m, 1.0));
    m.toolActor->SetVisibility(true);
  } else {
    m.toolActor->SetVisibility(false);
  }

  const double aspect = double(m.opt.width_px) / m.opt.height_px;
  const ViewWindow view = frameCuttingZone(run.geometry, frame.tool_position_m, aspect, m.opt.framing);
  vtkCamera* cam = m.ren->GetActiveCamera();
  cam->SetFocalPoint(view.centre_x_um, view.centre_y_um, 0);
  cam->SetPosition(view.centre_x_um, view.centre_y_um, 1000);
  cam->SetParallelScale(view.height_um / 2);
  cam->SetClippingRange(900, 1100);
  if (m.overlays)
    m.overlays->update(frame, view, m.opt.width_px, m.opt.height_px, *m.mode, colors.legend);
  return m.window.renderToImage();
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
