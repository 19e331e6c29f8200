#include "studies/contact_sheet.h"

#include <vtkImageData.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/io/run_reader.h"
#include "render/frame_renderer.h"

namespace chipdem::studies {

namespace {

constexpr int kLabelHeight = 28;
constexpr int kGap = 4;

vtkSmartPointer<vtkImageData> blankRgb(int width, int height, unsigned char grey) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memset(image->GetScalarPointer(), grey, static_cast<std::size_t>(width) * height * 3);
  return image;
}

// Copies an RGB image into `sheet` with its lower-left corner at (x0, y0).
void blit(vtkImageData* tile, vtkImageData* sheet, int x0, int y0) {
  int td[3], sd[3];
  tile->GetDimensions(td);
  sheet->GetDimensions(sd);
  const int components = tile->GetNumberOfScalarComponents();
  for (int y = 0; y < td[1] && y0 + y < sd[1]; ++y) {
    for (int x = 0; x < td[0] && x0 + x < sd[0]; ++x) {
      auto* from = static_cast<unsigned char*>(tile->GetScalarPointer(x, y, 0));
      auto* to = static_cast<unsigned char*>(sheet->GetScalarPointer(x0 + x, y0 + y, 0));
      for (int c = 0; c < 3; ++c) to[c] = from[std::min(c, components - 1)];
    }
  }
}

// Draws `text` (black) into `sheet` with its lower-left corner near (x0, y0).
void drawLabel(const std::string& text, vtkImageData* sheet, int x0, int y0, int max_width) {
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || text.empty()) return;
  auto property = vtkSmartPointer<vtkTextProperty>::New();
  property->SetFontSize(15);
  property->SetColor(0, 0, 0);
  property->SetFontFamilyToArial();
  auto label = vtkSmartPointer<vtkImageData>::New();
  int extent[2] = {0, 0};
  if (!renderer->RenderString(property, vtkStdString(text), label, extent, 72)) return;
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
}

// The case's frame nearest the middle of its cut, or a grey tile when there is none.
vtkSmartPointer<vtkImageData> tileImage(const SheetTile& tile, render::FrameRenderer& renderer, int w, int h) {
  try {
    io::RunReader run(tile.run_path);
    if (run.frameCount() == 0) return blankRgb(w, h, 160);
    std::optional<io::BondTable> bonds = run.readBonds();
    renderer.setBonds(bonds ? &*bonds : nullptr);
    auto image = renderer.render(run.staticData(), run.readFrame(run.frameCount() / 2));
    renderer.setBonds(nullptr);
    return image;
  } catch (const std::exception&) {
    return blankRgb(w, h, 160);  // a failed or missing case: its label says so
  }
}

}  // namespace

vtkSmartPointer<vtkImageData> renderContactSheet(const std::vector<SheetTile>& tiles, const ContactSheetOptions& o) {
  if (tiles.empty()) throw std::invalid_argument("contact sheet: no cases to show");
  const int n = static_cast<int>(tiles.size());
  const int columns = o.columns > 0 ? std::min(o.columns, n) : static_cast<int>(std::ceil(std::sqrt(double(n))));
  const int rows = (n + columns - 1) / columns;
  const int cell_w = o.tile_width_px + kGap, cell_h = o.tile_height_px + kLabelHeight + kGap;
  auto sheet = blankRgb(columns * cell_w + kGap, rows * cell_h + kGap, 255);
  render::RenderOptions options;
  options.width_px = o.tile_width_px;
  options.height_px = o.tile_height_px;
  options.color_mode = o.color_mode;
  render::FrameRenderer renderer(options);
  for (int i = 0; i < n; ++i) {
    const int column = i % columns, row = rows - 1 - i / columns;  // image origin is bottom-left
    const int x0 = kGap + column * cell_w, y0 = kGap + row * cell_h;
    blit(tileImage(tiles[i], renderer, o.tile_width_px, o.tile_height_px), sheet, x0, y0 + kLabelHeight);
    drawLabel(tiles[i].label, sheet, x0 + 4, y0 + 6, o.tile_width_px - 8);
  }
  return sheet;
}

void writeContactSheet(const std::vector<SheetTile>& tiles, const ContactSheetOptions& options,
                       const std::string& png_path) {
  render::writePng(renderContactSheet(tiles, options), png_path);
}

}  // namespace chipdem::studies
