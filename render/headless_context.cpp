// Headless OpenGL for VTK: the one platform-specific unit of the render module.
//
// Why this file exists
// --------------------
// Debian 12's VTK 9.1 is built for X only (VTK_USE_X, no VTK_OPENGL_HAS_OSMESA/EGL): its default
// render window is vtkXOpenGLRenderWindow, which needs an X server even for off-screen rendering.
// chipdem must render with DISPLAY unset and no X server (no Xvfb either). So:
//
//  1. We create an OSMesa (Mesa software rasteriser) core-profile 3.2 context drawing into a
//     buffer we own, and hand it to VTK through vtkGenericOpenGLRenderWindow, answering its
//     MakeCurrent / IsCurrent events ourselves.
//  2. VTK initialises OpenGL through the system GLEW, which is built for GLX: glewInit() loads
//     functions with glXGetProcAddressARB and asks glXGetCurrentDisplay(); with no X server it
//     fails and nothing is drawn. We therefore define those GLX entry points here (the "GLX shim"):
//     procedure lookup is forwarded to OSMesaGetProcAddress, the display is a non-null dummy, the
//     GLX version is 1.4 and the GLX strings are empty (the real ones would crash in libX11 when
//     handed the dummy display).
//     The definitions must come before libGLX in symbol lookup: they live in the executable, which
//     therefore must export its symbols (CMake ENABLE_EXPORTS ON on every executable that renders:
//     chipdem, chipdem_render_tests, chipdem_bench_render). They sit in this translation unit on
//     purpose: OffscreenWindow is always used, so the linker always pulls this object file (and the
//     shim with it) out of the static render library.
//     OSMesa is linked directly (render/CMakeLists.txt) so GL calls VTK makes without the loader
//     also land in OSMesa.
//
// Where VTK itself was built with OSMesa (VTK_OPENGL_HAS_OSMESA), vtkOSOpenGLRenderWindow does all
// of this and neither the context code nor the shim is compiled.
#include "render/headless_context.h"

#include <vtkImageData.h>
#include <vtkRenderingOpenGLConfigure.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef VTK_OPENGL_HAS_OSMESA
#include <vtkOSOpenGLRenderWindow.h>
#else
#include <GL/osmesa.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>

// ---- The GLX shim (see the header comment). C linkage, signatures as in GL/glx.h. ----------
extern "C" {
using ShimProc = void (*)();
// Any non-null pointer will do: GLEW only tests it and passes it back to the functions below.
static int g_dummy_display = 0;

__attribute__((visibility("default"))) void* glXGetCurrentDisplay() { return &g_dummy_display; }
__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}
__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) { return ""; }
__attribute__((visibility("default"))) const char* glXQueryExtensionsString(void*, int) {
  return "";
}
__attribute__((visibility("default"))) const char* glXQueryServerString(void*, int, int) {
  return "";
}
__attribute__((visibility("default"))) ShimProc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<ShimProc>(&glXGetCurrentDisplay);
  if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<ShimProc>(&glXQueryVersion);
  return reinterpret_cast<ShimProc>(OSMesaGetProcAddress(n));
}
__attribute__((visibility("default"))) ShimProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
}  // extern "C"
#endif

namespace chipdem::render {

#ifdef VTK_OPENGL_HAS_OSMESA

struct OffscreenWindow::Impl {
  vtkSmartPointer<vtkOSOpenGLRenderWindow> win = vtkSmartPointer<vtkOSOpenGLRenderWindow>::New();
};

OffscreenWindow::OffscreenWindow(int w, int h) : impl_(std::make_unique<Impl>()) {
  impl_->win->SetOffScreenRendering(1);
  impl_->win->SetSize(w, h);
}
OffscreenWindow::~OffscreenWindow() { impl_->win->Finalize(); }
void OffscreenWindow::resize(int w, int h) { impl_->win->SetSize(w, h); }
const char* OffscreenWindow::backendName() { return "vtkOSOpenGLRenderWindow"; }

#else

struct OffscreenWindow::Impl {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> win =
      vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, the context's drawable
  int w = 0, h = 0;
  vtkSmartPointer<vtkCallbackCommand> onMakeCurrent, onIsCurrent, onSupports, onIsDirect;

  void makeCurrent() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }
};

OffscreenWindow::OffscreenWindow(int w, int h) : impl_(std::make_unique<Impl>()) {
  if (w <= 0 || h <= 0)
    throw std::invalid_argument("render window size must be positive, got " + std::to_string(w) +
                                "x" + std::to_string(h));
  const int attribs[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,       OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE,    OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("cannot create an OSMesa core-profile 3.2 context");
  impl_->w = w;
  impl_->h = h;
  impl_->buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
  impl_->makeCurrent();

  Impl* self = impl_.get();
  auto make = [self](auto fn) {
    auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
    cb->SetClientData(self);
    cb->SetCallback(fn);
    return cb;
  };
  impl_->onMakeCurrent = make([](vtkObject*, unsigned long, void* cd, void*) {
    static_cast<Impl*>(cd)->makeCurrent();
  });
  impl_->onIsCurrent = make([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<bool*>(call) = OSMesaGetCurrentContext() == static_cast<Impl*>(cd)->ctx;
  });
  impl_->onSupports = make([](vtkObject*, unsigned long, void*, void* call) {
    *static_cast<int*>(call) = 1;
  });
  impl_->onIsDirect = make([](vtkObject*, unsigned long, void*, void* call) {
    *static_cast<int*>(call) = 1;
  });
  auto& win = impl_->win;
  win->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->onMakeCurrent);
  win->AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->onIsCurrent);
  win->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, impl_->onSupports);
  win->AddObserver(vtkCommand::WindowIsDirectEvent, impl_->onIsDirect);
  win->SetOwnContext(false);
  win->SetIsCurrent(true);
  win->SetReadyForRendering(true);
  win->SetFrontLeftBuffer(GL_COLOR_ATTACHMENT0);
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(w, h);
}

OffscreenWindow::~OffscreenWindow() {
  impl_->makeCurrent();
  impl_->win->Finalize();
  impl_->win = nullptr;
  OSMesaDestroyContext(impl_->ctx);
}

void OffscreenWindow::resize(int w, int h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("render window size must be positive");
  if (w == impl_->w && h == impl_->h) return;
  impl_->w = w;
  impl_->h = h;
  impl_->buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
  impl_->makeCurrent();
  impl_->win->SetSize(w, h);
}

const char* OffscreenWindow::backendName() {
  return "OSMesa core-profile context + vtkGenericOpenGLRenderWindow (GLX shim)";
}

#endif

vtkRenderWindow* OffscreenWindow::window() const { return impl_->win; }
int OffscreenWindow::width() const { return impl_->win->GetSize()[0]; }
int OffscreenWindow::height() const { return impl_->win->GetSize()[1]; }

vtkSmartPointer<vtkImageData> OffscreenWindow::renderToImage() {
  impl_->win->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(impl_->win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(grab->GetOutput());
  return img;
}

}  // namespace chipdem::render
