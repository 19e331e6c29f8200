#include "render/overlays.h"

#include <vtkActor.h>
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
}

Overlays::~Overlays() = default;

void Overlays::update(const io::FrameState& frame, const ViewWindow& view, int w, int h,
                      const ColorMode& mode, const std::optional<Legend>& legendData) {
  const SceneStyle& s = mode.style;
  const int font = std::max(9, h / 28);
  const int margin = std::max(4, h / 60);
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

  impl_->modeText->SetInput((" " + mode.name + " ").c_str());
  styleText(impl_->modeText, s, std::max(8, font * 3 / 4), VTK_TEXT_RIGHT);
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

  if (legendData && mode.has_legend) {
    const int nColors = 256;
    impl_->lut->SetNumberOfTableValues(nColors);
    impl_->lut->SetRange(legendData->min, legendData->max);
    for (int i = 0; i < nColors; ++i) {
      Rgb8 c = legendData->map(i / double(nColors - 1));
      impl_->lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    }
    impl_->lut->Build();
    impl_->legend->SetTitle(legendData->title.c_str());
    for (vtkTextProperty* tp : {impl_->legend->GetTitleTextProperty(),
                                impl_->legend->GetLabelTextProperty()}) {
      tp->SetColor(s.text[0], s.text[1], s.text[2]);
      tp->SetFontFamilyToArial();
      tp->SetShadow(false);
      tp->SetBold(false);
      tp->SetItalic(false);
      tp->SetFontSize(std::max(8, font * 4 / 5));
    }
    impl_->legend->SetLabelFormat("%-6.4g");
    impl_->legend->SetPosition(0.84, 0.10);
    impl_->legend->SetPosition2(0.15, 0.76);
    impl_->legend->SetBarRatio(0.25);
    impl_->legend->SetVisibility(true);
  } else {
    impl_->legend->SetVisibility(false);
  }
}

}  // namespace chipdem::render
