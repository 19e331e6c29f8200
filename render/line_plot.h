#pragma once
// A small, reusable 2-D line-plot API on top of VTK's ChartsCore (vtkChartXY in a vtkContextView),
// drawn off-screen through the same OSMesa window as the frames. Used by `chipdem plot` and by
// studies (force-versus-angle plots): named series, optional error bars, horizontal mean lines,
// shaded bands, axis titles with units, PNG and CSV output.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "render/color_modes.h"

class vtkImageData;

namespace chipdem::render {

struct PlotSeries {
  enum class Style { kLine, kPoints, kLineAndPoints };
  enum class Marker { kCircle, kDiamond, kSquare, kCross, kPlus };
  std::string name;
  std::vector<double> x, y;
  std::vector<double> y_error;  // empty, or one half-width per point (drawn as error bars)
  Style style = Style::kLine;
  std::optional<Rgb8> color;   // default: the plot's palette, in order
  float line_width = 2.0f;
  std::vector<std::string> point_labels;  // empty, or one text per point, drawn beside it
  Marker marker = Marker::kCircle;        // of kPoints and kLineAndPoints
  float marker_size = 0;                  // of kPoints, pixels; 0: VTK's default
  // Drawn at x + x_offset (so that series at the same x do not hide each other); the CSV keeps x.
  double x_offset = 0;
};

// A horizontal band y_low..y_high over x_from..x_to (e.g. mean +- one standard deviation over the
// steady part of a cut), drawn translucent under the series, with an optional centre line.
struct PlotBand {
  std::string name;
  double x_from = 0, x_to = 0, y_low = 0, y_high = 0;
  std::optional<double> centre_line_y;
  std::optional<Rgb8> color;
};

class LinePlot {
 public:
  LinePlot(std::string title, std::string x_title, std::string y_title);

  LinePlot& add(PlotSeries series);
  LinePlot& add(PlotBand band);
  // Optional fixed axis ranges (default: fitted to the data).
  LinePlot& setXRange(double lo, double hi);
  LinePlot& setYRange(double lo, double hi);
  // Logarithmic axes (for data spanning decades, e.g. error against cost); points <= 0 are
  // then not drawn by VTK, so callers leave them out.
  LinePlot& setLogScale(bool x, bool y);

  const std::string& title() const { return title_; }
  LinePlot& setTitle(std::string title) {
    title_ = std::move(title);
    return *this;
  }
  const std::vector<PlotSeries>& series() const { return series_; }
  const std::vector<PlotBand>& bands() const { return bands_; }

  // Renders off-screen (RGB image). Throws std::invalid_argument for a size <= 0 or when a
  // series' x, y, y_error and point_labels lengths disagree.
  vtkSmartPointer<vtkImageData> render(int width_px, int height_px) const;
  void writePng(const std::string& path, int width_px = 960, int height_px = 540) const;
  // CSV of the series: when all series share the same x, one column per series (and per error);
  // otherwise long format `series,x,y,y_error`. Headers are the axis titles / series names.
  void writeCsv(const std::string& path) const;

 private:
  std::string title_, x_title_, y_title_;
  std::vector<PlotSeries> series_;
  std::vector<PlotBand> bands_;
  std::optional<std::pair<double, double>> x_range_, y_range_;
  bool log_x_ = false, log_y_ = false;
};

}  // namespace chipdem::render
