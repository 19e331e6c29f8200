#include "render/overlays.h"

#include "render/image_compose.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkStdString.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>
#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace chipdem::render {

double niceScaleBarLength_um(double width_um, double fraction) {
  const double target = std::max(width_um * fraction, 1e-9);
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  double best = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p <= target * 1.25) best = m * p;
  return best;
}

namespace {
int baseFont(int h) { return std::max(9, h / 28); }
int baseMargin(int h) { return std::max(4, h / 60); }

int textWidth(const std::string& text, int font_px) { return labelWidth(text, font_px); }

void styleText(vtkTextActor* a, const SceneStyle& s, int font_px, int justification) {
  vtkTextProperty* p = a->GetTextProperty();
  p->SetFontFamilyToArial();
  p->SetFontSize(font_px);
  p->SetColor(s.text[0], s.text[1], s.text[2]);
  p->SetBackgroundColor(s.text_box[0], s.text_box[1], s.text_box[2]);
  p->SetBackgroundOpacity(0.55);
  p->SetFrame(false);
  p->SetJustification(justification);
  p->SetVerticalJustificationToTop();
}
}  // namespace

int fittedFontSize(const std::string& text, int font_px, int max_width_px) {
  int f = std::max(6, font_px);
  while (f > 6 && textWidth(text, f) > max_width_px) --f;
  return f;
}

static const double kBarTop = 0.80;  // the colour bar's top, a fraction of the height

TextBox legendTitleBox(const std::string& title, int w, int h) {
  const int margin = baseMargin(h);
  const int font = fittedFontSize(" " + title + " ", std::max(8, baseFont(h) * 4 / 5), w * 45 / 100);
  TextBox b;
  b.x1 = w - margin;
  b.x0 = b.x1 - textWidth(" " + title + " ", font);
  b.y0 = static_cast<int>(kBarTop * h) + margin;
  b.y1 = b.y0 + font + font / 3;
  return b;
}

namespace {
// Swatches of a discrete key: one filled square per entry, in display pixels.
vtkSmartPointer<vtkPolyData> swatches(const std::vector<KeyEntry>& key, int x0, int y_top, int size, int pitch) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetNumberOfComponents(3);
  for (std::size_t k = 0; k < key.size(); ++k) {
    const double y1 = y_top - static_cast<double>(k) * pitch, y0 = y1 - size;
    const vtkIdType q[4] = {pts->InsertNextPoint(x0, y0, 0), pts->InsertNextPoint(x0 + size, y0, 0),
                            pts->InsertNextPoint(x0 + size, y1, 0), pts->InsertNextPoint(x0, y1, 0)};
    cells->InsertNextCell(4, q);
    const unsigned char c[3] = {key[k].color.r, key[k].color.g, key[k].color.b};
    for (int i = 0; i < 4; ++i) rgb->InsertNextTypedTuple(c);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  pd->GetPointData()->SetScalars(rgb);
  return pd;
}
}  // namespace

struct Overlays::Impl {
  vtkRenderer* ren = nullptr;
  vtkSmartPointer<vtkTextActor> timeText = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkTextActor> forceText = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkTextActor> modeText = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkTextActor> barText = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkActor> bar = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPolyDataMapper> barMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkScalarBarActor> legend = vtkSmartPointer<vtkScalarBarActor>::New();
  vtkSmartPointer<vtkLookupTable> lut = vtkSmartPointer<vtkLookupTable>::New();
  vtkSmartPointer<vtkTextActor> legendTitle = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkActor2D> keySwatches = vtkSmartPointer<vtkActor2D>::New();
  vtkSmartPointer<vtkPolyDataMapper2D> keyMapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  std::vector<vtkSmartPointer<vtkTextActor>> keyLabels;
};

Overlays::Overlays(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  impl_->ren = renderer;
  for (auto* a : {impl_->timeText.Get(), impl_->forceText.Get(), impl_->modeText.Get(),
                  impl_->barText.Get()})
    renderer->AddActor2D(a);
  impl_->bar->SetMapper(impl_->barMapper);
  impl_->bar->GetProperty()->SetLighting(false);
  renderer->AddActor(impl_->bar);
  impl_->legend->SetLookupTable(impl_->lut);
  impl_->legend->SetNumberOfLabels(5);
  impl_->legend->SetOrientationToVertical();
  impl_->legend->UnconstrainedFontSizeOn();
  renderer->AddActor2D(impl_->legend);
  renderer->AddActor2D(impl_->legendTitle);
  impl_->keyMapper->SetColorModeToDirectScalars();
  impl_->keyMapper->ScalarVisibilityOn();
  impl_->keySwatches->SetMapper(impl_->keyMapper);
  renderer->AddActor2D(impl_->keySwatches);
}

Overlays::~Overlays() = default;

void Overlays::update(const io::FrameState& frame, const ViewWindow& view, int w, int h,
                      const ColorMode& mode, const ColorResult& colors, const std::string& camera_key) {
  const std::optional<Legend>& legendData = colors.legend;
  const SceneStyle& s = mode.style;
  const int font = baseFont(h);
  const int margin = baseMargin(h);
  char buf[256];

  std::snprintf(buf, sizeof buf, " t = %.2f \xC2\xB5s   cut = %.1f \xC2\xB5m ", frame.time_s * 1e6,
                frame.cut_length_m * 1e6);
  impl_->timeText->SetInput(buf);
  styleText(impl_->timeText, s, font, VTK_TEXT_LEFT);
  impl_->timeText->SetDisplayPosition(margin, h - margin);

  std::snprintf(buf, sizeof buf, " F_c = %.2f N/mm   F_t = %.2f N/mm ", frame.F_c_N_per_mm,
                frame.F_t_N_per_mm);
  impl_->forceText->SetInput(buf);
  styleText(impl_->forceText, s, font, VTK_TEXT_RIGHT);
  impl_->forceText->SetDisplayPosition(w - margin, h - margin);

  // The camera's key: its frame rate and exposure beside the mode's name.
  const std::string modeLine = " " + mode.name + (camera_key.empty() ? "" : ": " + camera_key) + " ";
  impl_->modeText->SetInput(modeLine.c_str());
  styleText(impl_->modeText, s, fittedFontSize(modeLine, camera_key.empty() ? std::max(8, font * 3 / 4) : std::max(8, font * 4 / 5), w * 55 / 100),
            VTK_TEXT_RIGHT);
  impl_->modeText->GetTextProperty()->SetVerticalJustificationToBottom();
  impl_->modeText->SetDisplayPosition(w - margin, margin);

  // Scale bar: a filled rectangle in world units (um) near the bottom-left corner.
  const double len = niceScaleBarLength_um(view.width_um);
  const double umPerPx = view.width_um / w;
  const double x0 = view.centre_x_um - view.width_um / 2 + 2 * margin * umPerPx;
  const double y0 = view.centre_y_um - view.height_um / 2 + 2 * margin * umPerPx;
  const double thick = std::max(3.0, h / 90.0) * umPerPx;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->InsertNextPoint(x0, y0, 2);
  pts->InsertNextPoint(x0 + len, y0, 2);
  pts->InsertNextPoint(x0 + len, y0 + thick, 2);
  pts->InsertNextPoint(x0, y0 + thick, 2);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType quad[4] = {0, 1, 2, 3};
  cells->InsertNextCell(4, quad);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  impl_->barMapper->SetInputData(pd);
  impl_->bar->GetProperty()->SetColor(s.text[0], s.text[1], s.text[2]);
  if (s.text[0] < 0.5) impl_->bar->GetProperty()->SetColor(0.0, 0.0, 0.0);

  std::snprintf(buf, sizeof buf, " %g \xC2\xB5m ", len);
  impl_->barText->SetInput(buf);
  styleText(impl_->barText, s, std::max(8, font * 4 / 5), VTK_TEXT_LEFT);
  impl_->barText->GetTextProperty()->SetVerticalJustificationToBottom();
  impl_->barText->SetDisplayPosition(2 * margin, 2 * margin + static_cast<int>(thick / umPerPx) + 2);

  const int small = std::max(8, font * 4 / 5);
  if (legendData && mode.has_legend) {
    const int nColors = 256;
    impl_->lut->SetNumberOfTableValues(nColors);
    impl_->lut->SetRange(legendData->min, legendData->max);
    for (int i = 0; i < nColors; ++i) {
      Rgb8 c = legendData->map(i / double(nColors - 1));
      impl_->lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    }
    impl_->lut->Build();
    // The title is drawn apart, above the bar, and shrunk to fit the frame (the bar's own title
    // is cut at its box's width).
    impl_->legend->SetTitle("");
    for (vtkTextProperty* tp : {impl_->legend->GetTitleTextProperty(),
                                impl_->legend->GetLabelTextProperty()}) {
      tp->SetColor(s.text[0], s.text[1], s.text[2]);
      tp->SetFontFamilyToArial();
      tp->SetShadow(false);
      tp->SetBold(false);
      tp->SetItalic(false);
      tp->SetFontSize(small);
    }
    impl_->legend->SetLabelFormat("%-6.4g");
    impl_->legend->SetPosition(0.86, 0.12);
    impl_->legend->SetPosition2(0.13, kBarTop - 0.12);
    impl_->legend->SetBarRatio(0.28);
    impl_->legend->SetVisibility(true);
    const TextBox box = legendTitleBox(legendData->title, w, h);
    const std::string title = " " + legendData->title + " ";
    impl_->legendTitle->SetInput(title.c_str());
    styleText(impl_->legendTitle, s, fittedFontSize(title, small, w * 45 / 100), VTK_TEXT_RIGHT);
    impl_->legendTitle->GetTextProperty()->SetVerticalJustificationToBottom();
    impl_->legendTitle->SetDisplayPosition(box.x1, box.y0);
    impl_->legendTitle->SetVisibility(true);
  } else {
    impl_->legend->SetVisibility(false);
    impl_->legendTitle->SetVisibility(false);
  }

  // A discrete key: swatches and labels at the right, from below the force line down.
  const std::vector<KeyEntry>& key = colors.key;
  while (impl_->keyLabels.size() < key.size()) {
    impl_->keyLabels.push_back(vtkSmartPointer<vtkTextActor>::New());
    impl_->ren->AddActor2D(impl_->keyLabels.back());
  }
  for (std::size_t k = 0; k < impl_->keyLabels.size(); ++k) impl_->keyLabels[k]->SetVisibility(k < key.size());
  impl_->keySwatches->SetVisibility(!key.empty());
  if (!key.empty()) {
    int labelWidth = 0;
    for (const KeyEntry& e : key) labelWidth = std::max(labelWidth, textWidth(" " + e.label + " ", small));
    const int size = small, pitch = small + small / 2;
    const int x0 = w - margin - labelWidth - size - margin / 2;
    const int yTop = h - 3 * margin - font - font / 2;
    impl_->keyMapper->SetInputData(swatches(key, x0, yTop, size, pitch));
    for (std::size_t k = 0; k < key.size(); ++k) {
      vtkTextActor* label = impl_->keyLabels[k];
      label->SetInput((" " + key[k].label + " ").c_str());
      styleText(label, s, small, VTK_TEXT_LEFT);
      label->GetTextProperty()->SetVerticalJustificationToCentered();
      label->SetDisplayPosition(x0 + size + margin / 2, yTop - static_cast<int>(k) * pitch - size / 2);
    }
  }
}

}  // namespace chipdem::render
