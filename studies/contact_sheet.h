#pragma once
// The contact sheet of a study: one mid-cut frame per case (the camera colour mode) in a grid,
// each tile labelled with its case, so the chip mechanisms of all cases compare at a glance.
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkImageData;

namespace chipdem::studies {

struct SheetTile {
  std::string label;     // drawn under the frame
  std::string run_path;  // run.h5; empty or unreadable: a blank tile saying so
};

struct ContactSheetOptions {
  int tile_width_px = 480;
  int tile_height_px = 270;
  int columns = 0;  // 0: ceil(sqrt(tiles))
  std::string color_mode = "camera";
};

// Renders the sheet (RGB). Throws std::invalid_argument when there are no tiles.
vtkSmartPointer<vtkImageData> renderContactSheet(const std::vector<SheetTile>& tiles,
                                                 const ContactSheetOptions& options);

// Renders and writes the sheet as PNG.
void writeContactSheet(const std::vector<SheetTile>& tiles, const ContactSheetOptions& options,
                       const std::string& png_path);

}  // namespace chipdem::studies
