#include "render/image_compose.h"

#include <vtkImageDifference.h>

#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace chipdem::render {

vtkSmartPointer<vtkImageData> blankRgb(int width, int height, unsigned char grey) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memset(image->GetScalarPointer(), grey, static_cast<std::size_t>(width) * height * 3);
  return image;
}

// Copies `tile` (any scalar type, 1..4 components) into the RGB `sheet` at (x0, y0), times gain.
void blit(vtkImageData* tile, vtkImageData* sheet, int x0, int y0, double gain) {
  int td[3], sd[3];
  tile->GetDimensions(td);
  sheet->GetDimensions(sd);
  const int components = tile->GetNumberOfScalarComponents();
  for (int y = 0; y < td[1] && y0 + y < sd[1]; ++y) {
    for (int x = 0; x < td[0] && x0 + x < sd[0]; ++x) {
      auto* to = static_cast<unsigned char*>(sheet->GetScalarPointer(x0 + x, y0 + y, 0));
      for (int c = 0; c < 3; ++c) {
        const double v = tile->GetScalarComponentAsDouble(x, y, 0, std::min(c, components - 1)) * gain;
        to[c] = static_cast<unsigned char>(std::clamp(v, 0.0, 255.0));
      }
    }
  }
}

// Draws `text` (black) into `sheet` with its lower-left corner near (x0, y0).
int drawLabel(const std::string& text, vtkImageData* sheet, int x0, int y0, int max_width, int font_size,
              const unsigned char* rgb) {
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || text.empty()) return 0;
  auto property = vtkSmartPointer<vtkTextProperty>::New();
  property->SetFontSize(font_size);
  if (rgb) property->SetColor(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
  else property->SetColor(0, 0, 0);
  property->SetFontFamilyToArial();
  auto label = vtkSmartPointer<vtkImageData>::New();
  int extent[2] = {0, 0};
  if (!renderer->RenderString(property, vtkStdString(text), label, extent, 72)) return 0;
  int ld[3], sd[3];
  label->GetDimensions(ld);
  sheet->GetDimensions(sd);
  const int components = label->GetNumberOfScalarComponents();
  for (int y = 0; y < std::min(ld[1], extent[1]); ++y) {
    for (int x = 0; x < std::min({ld[0], extent[0], max_width}); ++x) {
      if (x0 + x >= sd[0] || y0 + y >= sd[1]) continue;
      auto* from = static_cast<unsigned char*>(label->GetScalarPointer(x, y, 0));
      auto* to = static_cast<unsigned char*>(sheet->GetScalarPointer(x0 + x, y0 + y, 0));
      const double alpha = components == 4 ? from[3] / 255.0 : 1.0;
      for (int c = 0; c < 3; ++c) to[c] = static_cast<unsigned char>(to[c] * (1 - alpha) + from[c] * alpha);
    }
  }
  return std::min({ld[0], extent[0], max_width});
}

int labelWidth(const std::string& text, int font_size) {
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || text.empty()) return 0;
  auto property = vtkSmartPointer<vtkTextProperty>::New();
  property->SetFontFamilyToArial();
  property->SetFontSize(font_size);
  int bbox[4] = {0, 0, 0, 0};
  if (!renderer->GetBoundingBox(property, vtkStdString(text), bbox, 72)) return 0;
  return bbox[1] - bbox[0] + 1;
}

void fillRect(vtkImageData* sheet, int x0, int y0, int x1, int y1, const unsigned char* rgb, double opacity) {
  int sd[3];
  sheet->GetDimensions(sd);
  for (int y = std::max(0, y0); y < std::min(y1, sd[1]); ++y)
    for (int x = std::max(0, x0); x < std::min(x1, sd[0]); ++x) {
      auto* to = static_cast<unsigned char*>(sheet->GetScalarPointer(x, y, 0));
      for (int c = 0; c < 3; ++c)
        to[c] = static_cast<unsigned char>(std::lround(to[c] * (1 - opacity) + rgb[c] * opacity));
    }
}

double imageDifference(vtkImageData* image, vtkImageData* reference, vtkSmartPointer<vtkImageData>* diff) {
  auto d = vtkSmartPointer<vtkImageDifference>::New();
  d->SetInputData(image);
  d->SetImageData(reference);
  d->Update();
  if (diff) {
    *diff = vtkSmartPointer<vtkImageData>::New();
    (*diff)->DeepCopy(d->GetOutput());
  }
  return d->GetThresholdedError();
}

}  // namespace chipdem::render
