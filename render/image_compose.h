#pragma once
// Composing RGB images from tiles and text labels (contact sheets, compare side-by-sides).
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <climits>
#include <string>

namespace chipdem::render {

// A width x height RGB image filled with one grey level.
vtkSmartPointer<vtkImageData> blankRgb(int width, int height, unsigned char grey);
// Copies `tile` (any scalar type, 1..4 components) into the RGB `sheet` with its lower-left
// corner at (x0, y0), times `gain`, clipped to the sheet.
void blit(vtkImageData* tile, vtkImageData* sheet, int x0, int y0, double gain = 1.0);
// Draws `text` (black unless `rgb` says otherwise, alpha-blended) into `sheet` with its
// lower-left corner near (x0, y0), at most `max_width` pixels wide; returns its width drawn.
int drawLabel(const std::string& text, vtkImageData* sheet, int x0, int y0, int max_width = INT_MAX,
              int font_size = 15, const unsigned char* rgb = nullptr);
// Width in pixels of `text` as drawLabel and the frames' overlays draw it (Arial, 72 dpi).
int labelWidth(const std::string& text, int font_size);
// Fills the rectangle [x0, x1) x [y0, y1) of the RGB `sheet` (clipped) with `rgb`, blended at `opacity`.
void fillRect(vtkImageData* sheet, int x0, int y0, int x1, int y1, const unsigned char* rgb, double opacity = 1.0);
// VTK's thresholded image difference of `image` against `reference` (vtkImageDifference: small
// shifts and one-level changes forgiven), the error the regression tests and `compare` judge by;
// with `diff`, the difference image too.
double imageDifference(vtkImageData* image, vtkImageData* reference, vtkSmartPointer<vtkImageData>* diff = nullptr);

}  // namespace chipdem::render
