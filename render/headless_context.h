#pragma once
// An off-screen VTK render window that works with no display server (DISPLAY unset, no X, no
// Xvfb). Every VTK drawing in chipdem (frames and charts) goes through this one class.
#include <memory>
#include <vtkSmartPointer.h>

class vtkRenderWindow;
class vtkImageData;

namespace chipdem::render {

class OffscreenWindow {
 public:
  OffscreenWindow(int width_px, int height_px);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkRenderWindow* window() const;
  // Changes the size of the drawing buffer (and of the VTK window).
  void resize(int width_px, int height_px);
  int width() const;
  int height() const;
  // Renders the window and reads the image back (RGB, 3 components, origin bottom-left).
  vtkSmartPointer<vtkImageData> renderToImage();
  // "osmesa+generic-window (GLX shim)" or "vtkOSOpenGLRenderWindow": for logs and reports.
  static const char* backendName();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chipdem::render
