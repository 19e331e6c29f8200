#include "render/line_plot.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "render/frame_renderer.h"
#include "render/headless_context.h"

namespace chipdem::render {

namespace {
const Rgb8 kPalette[] = {{31, 100, 180}, {214, 95, 20}, {40, 150, 60},
                         {180, 40, 50},  {120, 80, 170}, {110, 110, 110}};

vtkSmartPointer<vtkTable> makeTable(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::string& xn, const std::string& yn) {
  auto t = vtkSmartPointer<vtkTable>::New();
  auto ax = vtkSmartPointer<vtkDoubleArray>::New();
  ax->SetName(xn.c_str());
  auto ay = vtkSmartPointer<vtkDoubleArray>::New();
  ay->SetName(yn.c_str());
  t->AddColumn(ax);
  t->AddColumn(ay);
  t->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    t->SetValue(static_cast<vtkIdType>(i), 0, x[i]);
    t->SetValue(static_cast<vtkIdType>(i), 1, y[i]);
  }
  return t;
}

void styleAxis(vtkAxis* a, const std::string& title, int font) {
  a->SetTitle(title);
  a->GetTitleProperties()->SetFontSize(font);
  a->GetTitleProperties()->SetBold(false);
  a->GetTitleProperties()->SetColor(0, 0, 0);
  a->GetLabelProperties()->SetFontSize(font - 2);
  a->GetLabelProperties()->SetColor(0.1, 0.1, 0.1);
  a->GetGridPen()->SetColor(220, 220, 220, 255);
}

// Scene pixel of a data value along an axis laid out by a first render (log-aware: the axis'
// minimum and maximum are log10 values when its log scale is active).
double pixelAlong(vtkAxis* a, double value, int component) {
  const double v = a->GetLogScaleActive() ? std::log10(value) : value;
  const double lo = a->GetMinimum(), hi = a->GetMaximum();
  const float p1 = a->GetPoint1()[component], p2 = a->GetPoint2()[component];
  return hi > lo ? p1 + (v - lo) / (hi - lo) * (p2 - p1) : p1;
}

// Text beside each labelled point, placed after the chart has been laid out.
void addPointLabels(const std::vector<PlotSeries>& series, vtkChartXY* chart, vtkRenderer* renderer, int font,
                    std::vector<vtkSmartPointer<vtkTextActor>>& keep) {
  vtkAxis* x_axis = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y_axis = chart->GetAxis(vtkAxis::LEFT);
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.point_labels.size(); ++i) {
      if (s.point_labels[i].empty() || !std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if ((x_axis->GetLogScaleActive() && s.x[i] <= 0) || (y_axis->GetLogScaleActive() && s.y[i] <= 0)) continue;
      auto text = vtkSmartPointer<vtkTextActor>::New();
      text->SetInput(s.point_labels[i].c_str());
      text->GetTextProperty()->SetFontSize(font - 3);
      text->GetTextProperty()->SetColor(0.15, 0.15, 0.15);
      text->SetDisplayPosition(static_cast<int>(pixelAlong(x_axis, s.x[i], 0)) + 6,
                               static_cast<int>(pixelAlong(y_axis, s.y[i], 1)) + 4);
      renderer->AddActor2D(text);
      keep.push_back(text);
    }
  }
}

int vtkMarker(PlotSeries::Marker marker) {
  switch (marker) {
    case PlotSeries::Marker::kCircle: return vtkPlotPoints::CIRCLE;
    case PlotSeries::Marker::kDiamond: return vtkPlotPoints::DIAMOND;
    case PlotSeries::Marker::kSquare: return vtkPlotPoints::SQUARE;
    case PlotSeries::Marker::kCross: return vtkPlotPoints::CROSS;
    case PlotSeries::Marker::kPlus: return vtkPlotPoints::PLUS;
  }
  return vtkPlotPoints::CIRCLE;
}

bool anyPointLabels(const std::vector<PlotSeries>& series) {
  for (const PlotSeries& s : series)
    if (!s.point_labels.empty()) return true;
  return false;
}
}  // namespace

LinePlot::LinePlot(std::string title, std::string x_title, std::string y_title)
    : title_(std::move(title)), x_title_(std::move(x_title)), y_title_(std::move(y_title)) {}

LinePlot& LinePlot::add(PlotSeries s) {
  if (s.x.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.name + "\": x and y lengths differ");
  if (!s.y_error.empty() && s.y_error.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.name + "\": y_error length differs");
  if (!s.point_labels.empty() && s.point_labels.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.name + "\": point_labels length differs");
  series_.push_back(std::move(s));
  return *this;
}
LinePlot& LinePlot::add(PlotBand b) {
  bands_.push_back(std::move(b));
  return *this;
}
LinePlot& LinePlot::setXRange(double lo, double hi) {
  x_range_ = {lo, hi};
  return *this;
}
LinePlot& LinePlot::setYRange(double lo, double hi) {
  y_range_ = {lo, hi};
  return *this;
}
LinePlot& LinePlot::setLogScale(bool x, bool y) {
  log_x_ = x;
  log_y_ = y;
  return *this;
}

vtkSmartPointer<vtkImageData> LinePlot::render(int w, int h) const {
  if (w <= 0 || h <= 0) throw std::invalid_argument("plot size must be positive");
  OffscreenWindow window(w, h);
  auto view = vtkSmartPointer<vtkContextView>::New();
  view->SetRenderWindow(window.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  view->GetScene()->AddItem(chart);
  const int font = std::max(10, h / 36);
  chart->SetTitle(title_);
  chart->GetTitleProperties()->SetFontSize(font + 2);
  chart->GetTitleProperties()->SetColor(0, 0, 0);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), x_title_, font);
  styleAxis(chart->GetAxis(vtkAxis::LEFT), y_title_, font);
  chart->SetShowLegend(true);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(font - 1);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);

  std::size_t colorIndex = 0;
  auto nextColor = [&](const std::optional<Rgb8>& c) {
    return c ? *c : kPalette[colorIndex++ % (sizeof kPalette / sizeof kPalette[0])];
  };
  // vtkPlot keeps a pointer to its table: keep them alive until rendered.
  std::vector<vtkSmartPointer<vtkTable>> tables;

  for (const PlotBand& b : bands_) {
    const Rgb8 c = b.color ? *b.color : Rgb8{120, 120, 120};
    auto t = vtkSmartPointer<vtkTable>::New();
    for (const char* n : {"x", "low", "high"}) {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetName(n);
      t->AddColumn(a);
    }
    const vtkIdType rows = 11;
    t->SetNumberOfRows(rows);
    for (vtkIdType r = 0; r < rows; ++r) {
      t->SetValue(r, 0, b.x_from + (b.x_to - b.x_from) * double(r) / (rows - 1));
      t->SetValue(r, 1, b.y_low);
      t->SetValue(r, 2, b.y_high);
    }
    tables.push_back(t);
    auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
    area->SetInputData(t);
    area->SetInputArray(0, "x");
    area->SetInputArray(1, "low");
    area->SetInputArray(2, "high");
    area->SetColor(c.r, c.g, c.b, 70);
    area->SetLabel(b.name);
    if (b.centre_line_y) {
      auto tl = makeTable({b.x_from, b.x_to}, {*b.centre_line_y, *b.centre_line_y}, "x", "y");
      tables.push_back(tl);
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(tl, 0, 1);
      line->SetColor(c.r, c.g, c.b, 255);
      line->SetWidth(1.5f);
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
      line->SetLegendVisibility(false);
    }
  }

  for (const PlotSeries& s : series_) {
    const Rgb8 c = nextColor(s.color);
    std::vector<double> drawnX = s.x;
    for (double& v : drawnX) v += s.x_offset;
    auto t = makeTable(drawnX, s.y, x_title_, s.name);
    tables.push_back(t);
    if (s.style != PlotSeries::Style::kPoints) {
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(t, 0, 1);
      line->SetColor(c.r, c.g, c.b, 255);
      line->SetWidth(s.line_width);
      line->SetLabel(s.name);
      if (auto* pl = vtkPlotLine::SafeDownCast(line))
        pl->SetMarkerStyle(s.style == PlotSeries::Style::kLineAndPoints ? vtkMarker(s.marker) : vtkPlotPoints::NONE);
    } else {
      vtkPlot* pts = chart->AddPlot(vtkChart::POINTS);
      pts->SetInputData(t, 0, 1);
      pts->SetColor(c.r, c.g, c.b, 255);
      pts->SetLabel(s.name);
      vtkPlotPoints::SafeDownCast(pts)->SetMarkerStyle(vtkMarker(s.marker));
      if (s.marker_size > 0) vtkPlotPoints::SafeDownCast(pts)->SetMarkerSize(s.marker_size);
    }
    const bool anyError = std::any_of(s.y_error.begin(), s.y_error.end(), [](double e) { return std::isfinite(e); });
    if (anyError) {
      // Error bars: one segment per point, drawn as a line plot of point pairs (no poly-line).
      std::vector<double> ex, ey;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.y_error[i])) continue;
        ex.push_back(drawnX[i]);
        ey.push_back(s.y[i] - s.y_error[i]);
        ex.push_back(drawnX[i]);
        ey.push_back(s.y[i] + s.y_error[i]);
      }
      auto te = makeTable(ex, ey, "x", s.name + " error");
      tables.push_back(te);
      auto* bars = vtkPlotLine::SafeDownCast(chart->AddPlot(vtkChart::LINE));
      bars->SetInputData(te, 0, 1);
      bars->SetPolyLine(false);
      bars->SetColor(c.r, c.g, c.b, 255);
      bars->SetWidth(1.0f);
      bars->SetLabel(s.name + " +- error");
      bars->SetLegendVisibility(false);
    }
  }

  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(log_x_);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(log_y_);
  // Unscaled: the ranges are data values, log scale or not.
  if (x_range_) {
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetUnscaledRange(x_range_->first, x_range_->second);
  }
  if (y_range_) {
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetUnscaledRange(y_range_->first, y_range_->second);
  }
  std::vector<vtkSmartPointer<vtkTextActor>> labels;
  if (anyPointLabels(series_)) {
    window.window()->Render();  // lays out the axes the labels are placed against
    addPointLabels(series_, chart, view->GetRenderer(), font, labels);
  }
  return window.renderToImage();
}

void LinePlot::writePng(const std::string& path, int w, int h) const {
  auto img = render(w, h);
  render::writePng(img, path);
}

void LinePlot::writeCsv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write CSV (folder missing or not writable)");
  out << std::setprecision(10);
  auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  };
  bool shared = !series_.empty();
  for (const auto& s : series_) shared = shared && s.x == series_.front().x;
  if (shared) {
    out << quote(x_title_);
    for (const auto& s : series_) {
      out << ',' << quote(s.name);
      if (!s.y_error.empty()) out << ',' << quote(s.name + " error");
    }
    out << '\n';
    for (std::size_t i = 0; i < series_.front().x.size(); ++i) {
      out << series_.front().x[i];
      for (const auto& s : series_) {
        out << ',' << s.y[i];
        if (!s.y_error.empty()) out << ',' << s.y_error[i];
      }
      out << '\n';
    }
  } else {
    out << "series," << quote(x_title_) << ',' << quote(y_title_) << ",error\n";
    for (const auto& s : series_)
      for (std::size_t i = 0; i < s.x.size(); ++i)
        out << quote(s.name) << ',' << s.x[i] << ',' << s.y[i] << ','
            << (s.y_error.empty() ? 0.0 : s.y_error[i]) << '\n';
  }
  if (!out) throw std::runtime_error(path + ": writing CSV failed");
}

}  // namespace chipdem::render
