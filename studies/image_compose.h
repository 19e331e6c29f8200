#pragma once
// Composing RGB images from tiles and text labels (contact sheets, compare side-by-sides).
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <climits>
#include <string>

namespace chipdem::studies {

// A width x height RGB image filled with one grey level.
vtkSmartPointer<vtkImageData> blankRgb(int width, int height, unsigned char grey);
// Copies `tile` (any scalar type, 1..4 components) into the RGB `sheet` with its lower-left
// corner at (x0, y0), times `gain`, clipped to the sheet.
void blit(vtkImageData* tile, vtkImageData* sheet, int x0, int y0, double gain = 1.0);
// Draws `text` (black, alpha-blended) into `sheet` with its lower-left corner near (x0, y0),
// at most `max_width` pixels wide.
void drawLabel(const std::string& text, vtkImageData* sheet, int x0, int y0, int max_width = INT_MAX,
               int font_size = 15);

}  // namespace chipdem::studies
