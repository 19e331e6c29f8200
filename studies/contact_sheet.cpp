#include "studies/contact_sheet.h"
#include "render/image_compose.h"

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

using render::blankRgb;
using render::blit;
using render::drawLabel;

namespace {

constexpr int kLabelHeight = 28;
constexpr int kGap = 4;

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
