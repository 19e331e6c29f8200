#include "studies/compare_runs.h"
#include "render/image_compose.h"
#include "studies/json_text.h"

#include <vtkImageData.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

#include "engine/io/run_reader.h"
#include "render/frame_renderer.h"
#include "render/movie_writer.h"

namespace chipdem::studies {

namespace fs = std::filesystem;

using render::blankRgb;
using render::blit;
using render::drawLabel;

namespace {

constexpr int kGap = 4;
constexpr int kLabelHeight = 24;
constexpr double kDiffGain = 4.0;  // the difference panel is amplified so small changes show

bool isStudyDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p / "summary.csv", ec) && fs::is_directory(p / "cases", ec);
}

std::string runFileOf(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return (fs::path(path) / "run.h5").string();
  return path;
}

std::string fmt(double v, int precision = 6) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

bool sameRel(double a, double b, double rtol, double scale = 0) {
  const double s = std::max({std::fabs(a), std::fabs(b), scale});
  return std::fabs(a - b) <= rtol * s;
}

// REF | NEW | difference, labelled, on a white sheet.
vtkSmartPointer<vtkImageData> sideBySide(vtkImageData* ref, vtkImageData* neu, vtkImageData* diff,
                                         const std::string& caption, double error) {
  int d[3];
  ref->GetDimensions(d);
  const int w = d[0], h = d[1];
  auto sheet = blankRgb(3 * w + 2 * kGap, h + kLabelHeight, 255);
  blit(ref, sheet, 0, 0);
  blit(neu, sheet, w + kGap, 0);
  blit(diff, sheet, 2 * (w + kGap), 0, kDiffGain);
  drawLabel("REF  " + caption, sheet, 4, h + 5);
  drawLabel("NEW", sheet, w + kGap + 4, h + 5);
  drawLabel("difference x" + fmt(kDiffGain, 2) + "  error " + fmt(error, 4), sheet, 2 * (w + kGap) + 4, h + 5);
  return sheet;
}

struct OpenedRun {
  std::unique_ptr<io::RunReader> reader;
  std::optional<io::BondTable> bonds;
};

OpenedRun openRun(const std::string& path, const char* role) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw CompareInputError(std::string(role) + ": no such file: " + path);
  OpenedRun r;
  try {
    r.reader = std::make_unique<io::RunReader>(path);
    r.bonds = r.reader->readBonds();
  } catch (const std::exception& e) {
    throw CompareInputError(std::string(role) + ": cannot read " + path + ": " + e.what());
  }
  return r;
}

// Throws when the two runs cannot be matched (geometry, disc count, frame count).
void checkMatch(const io::RunReader& a, const io::RunReader& b) {
  const auto& ga = a.staticData().geometry;
  const auto& gb = b.staticData().geometry;
  const std::string both = " (REF " + a.path() + ", NEW " + b.path() + ")";
  auto geom = [&](const char* name, double x, double y, double scale) {
    if (!sameRel(x, y, 1e-9, scale))
      throw CompareInputError(std::string("scene geometry does not match: ") + name + " is " + fmt(x, 10) +
                              " in REF but " + fmt(y, 10) + " in NEW" + both);
  };
  geom("workpiece_width_m", ga.workpiece_width_m, gb.workpiece_width_m, 0);
  geom("workpiece_height_m", ga.workpiece_height_m, gb.workpiece_height_m, 0);
  geom("disc_diameter_m", ga.disc_diameter_m, gb.disc_diameter_m, 0);
  geom("depth_of_cut_m", ga.depth_of_cut_m, gb.depth_of_cut_m, 0);
  if (a.staticData().particleCount() != b.staticData().particleCount())
    throw CompareInputError("scene geometry does not match: REF has " +
                            std::to_string(a.staticData().particleCount()) + " discs, NEW has " +
                            std::to_string(b.staticData().particleCount()) + both);
  if (a.frameCount() != b.frameCount())
    throw CompareInputError("frame times do not match: REF has " + std::to_string(a.frameCount()) +
                            " frames, NEW has " + std::to_string(b.frameCount()) + both);
  if (a.frameCount() == 0) throw CompareInputError("no frames to compare" + both);
}

double seriesValue(const io::ForceSeries& f, bool cutting, std::size_t i) {
  return cutting ? f.F_c_N_per_mm[i] : f.F_t_N_per_mm[i];
}

// NEW's series at time t (linear, clamped at the ends).
double interpolate(const io::ForceSeries& f, bool cutting, double t) {
  const std::size_t n = f.size();
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  if (t <= f.time_s.front()) return seriesValue(f, cutting, 0);
  if (t >= f.time_s.back()) return seriesValue(f, cutting, n - 1);
  const auto it = std::upper_bound(f.time_s.begin(), f.time_s.end(), t);
  const std::size_t j = static_cast<std::size_t>(it - f.time_s.begin());
  const double t0 = f.time_s[j - 1], t1 = f.time_s[j];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return seriesValue(f, cutting, j - 1) * (1 - w) + seriesValue(f, cutting, j) * w;
}

double steadyMean(const io::ForceSeries& f, bool cutting, const std::optional<io::RunSummary>& s) {
  if (s) return cutting ? s->mean_F_c_N_per_mm : s->mean_F_t_N_per_mm;
  if (f.size() == 0) return 0;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = f.size() / 2; i < f.size(); ++i, ++n) sum += seriesValue(f, cutting, i);
  return n ? sum / n : 0;
}

ForceDifference compareForce(const char* name, bool cutting, const io::ForceSeries& ref,
                             const io::ForceSeries& neu, const std::optional<io::RunSummary>& ref_sum,
                             const std::optional<io::RunSummary>& new_sum, double rtol) {
  ForceDifference d;
  d.name = name;
  double max_ref = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    max_ref = std::max(max_ref, std::fabs(seriesValue(ref, cutting, i)));
    const double diff = std::fabs(interpolate(neu, cutting, ref.time_s[i]) - seriesValue(ref, cutting, i));
    if (!(diff <= d.series_max_abs_diff_N_per_mm)) {
      d.series_max_abs_diff_N_per_mm = diff;
      d.series_max_abs_diff_time_s = ref.time_s[i];
    }
  }
  if (ref.size() == 0 && neu.size() != 0) d.series_max_abs_diff_N_per_mm = std::numeric_limits<double>::infinity();
  const double diff = d.series_max_abs_diff_N_per_mm;
  d.series_rel_diff = max_ref > 0 ? diff / max_ref : (diff > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  d.ref_mean_N_per_mm = steadyMean(ref, cutting, ref_sum);
  d.new_mean_N_per_mm = steadyMean(neu, cutting, new_sum);
  // Relative to |REF mean|, floored at 1 % of the series' peak so a mean near zero (F_t at some
  // angles) does not turn noise into an infinite relative difference.
  const double denominator = std::max(std::fabs(d.ref_mean_N_per_mm), 0.01 * max_ref);
  const double mean_diff = std::fabs(d.new_mean_N_per_mm - d.ref_mean_N_per_mm);
  d.mean_rel_diff = denominator > 0 ? mean_diff / denominator
                                    : (mean_diff > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  d.pass = d.mean_rel_diff <= rtol && d.series_rel_diff <= rtol;
  return d;
}

render::RenderOptions renderOptions(const CompareOptions& o) {
  render::RenderOptions r;
  r.width_px = o.width_px;
  r.height_px = o.height_px;
  r.color_mode = o.color_mode;
  return r;
}

std::string safeName(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return s;
}

// Renders every matched frame of both runs; calls `visit(k, time, ref_img, new_img, diff, error)`.
template <class Visit>
void forEachFramePair(const OpenedRun& ref, const OpenedRun& neu, const CompareOptions& o, Visit visit) {
  render::FrameRenderer ref_renderer(renderOptions(o)), new_renderer(renderOptions(o));
  ref_renderer.setBonds(ref.bonds ? &*ref.bonds : nullptr);
  new_renderer.setBonds(neu.bonds ? &*neu.bonds : nullptr);
  const int n = ref.reader->frameCount();
  io::FrameState last = ref.reader->readFrame(n - 1);
  const double time_scale = std::fabs(last.time_s);
  for (int k = 0; k < n; ++k) {
    const io::FrameState fa = ref.reader->readFrame(k);
    const io::FrameState fb = neu.reader->readFrame(k);
    if (!sameRel(fa.time_s, fb.time_s, kFrameTimeRtol, time_scale * 1e-3))
      throw CompareInputError("frame times do not match: frame " + std::to_string(k) + " is at t = " +
                              fmt(fa.time_s * 1e6, 12) + " us in REF but t = " + fmt(fb.time_s * 1e6, 12) +
                              " us in NEW (REF " + ref.reader->path() + ", NEW " + neu.reader->path() + ")");
    auto a = ref_renderer.render(ref.reader->staticData(), fa);
    auto b = new_renderer.render(neu.reader->staticData(), fb);
    vtkSmartPointer<vtkImageData> diff;
    const double error = render::imageDifference(b, a, &diff);
    visit(k, fa.time_s, a.Get(), b.Get(), diff.Get(), error);
  }
}

void makeFlipbook(CompareReport& report, const CompareOptions& o) {
  const RunComparison* worst = report.worst();
  if (!worst || worst->pass() || worst->frames.empty()) return;
  const fs::path frames_dir = fs::path(o.out_dir) / "flipbook_frames";
  try {
    fs::remove_all(frames_dir);
    fs::create_directories(frames_dir);
    OpenedRun ref = openRun(worst->ref_path, "REF"), neu = openRun(worst->new_path, "NEW");
    std::vector<std::string> pngs;
    forEachFramePair(ref, neu, o, [&](int k, double t, vtkImageData* a, vtkImageData* b, vtkImageData* d, double e) {
      const std::string png = (frames_dir / render::frameFileName(k)).string();
      render::writePng(sideBySide(a, b, d, worst->id + "  t = " + fmt(t * 1e6, 4) + " us", e), png);
      pngs.push_back(png);
    });
    const std::string movie =
        (fs::path(o.out_dir) / (render::ffmpegAvailable() ? "flipbook.mp4" : "flipbook.ogv")).string();
    render::writeMovie(pngs, movie, o.fps);
    report.movie = movie;
    fs::remove_all(frames_dir);
  } catch (const CompareInputError&) {
    throw;
  } catch (const std::exception& e) {
    if (o.log) *o.log << "compare: no flip-book: " << e.what() << '\n';
    std::error_code ec;
    fs::remove_all(frames_dir, ec);
  }
}

std::vector<std::string> studyCaseIds(const fs::path& dir) {
  std::ifstream csv(dir / "summary.csv");
  std::vector<std::string> ids;
  std::string line;
  if (!std::getline(csv, line)) return ids;  // header
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    std::string id = line.substr(0, line.find(','));
    if (id.size() >= 2 && id.front() == '"' && id.back() == '"') id = id.substr(1, id.size() - 2);
    if (!id.empty()) ids.push_back(id);
  }
  return ids;
}

}  // namespace

bool CompareReport::pass() const {
  if (!only_in_ref.empty() || !only_in_new.empty()) return false;
  for (const auto& r : runs)
    if (!r.pass()) return false;
  return true;
}

bool CompareReport::badInput() const {
  for (const auto& r : runs)
    if (r.bad_input) return true;
  return false;
}

const RunComparison* CompareReport::worst() const {
  const RunComparison* w = nullptr;
  for (const auto& r : runs) {
    if (!r.problem.empty() || r.frames.empty()) continue;
    if (!w || r.max_image_error > w->max_image_error ||
        (r.max_image_error == w->max_image_error && !r.pass() && w->pass()))
      w = &r;
  }
  return w;
}

std::string classifyCompareInput(const std::string& path, const char* role) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw CompareInputError(std::string(role) + ": no such file or folder: " + path);
  if (fs::is_directory(path, ec)) {
    if (isStudyDir(path)) return "study";
    if (fs::is_regular_file(fs::path(path) / "run.h5", ec)) return "run";
    throw CompareInputError(std::string(role) + ": " + path +
                            " is neither a run folder (no run.h5) nor a study folder (no summary.csv and cases/)");
  }
  return "run";
}

RunComparison compareRunFiles(const std::string& id, const std::string& ref_h5, const std::string& new_h5,
                              const CompareOptions& o) {
  RunComparison rc;
  rc.id = id;
  rc.ref_path = ref_h5;
  rc.new_path = new_h5;
  OpenedRun ref = openRun(ref_h5, "REF"), neu = openRun(new_h5, "NEW");
  checkMatch(*ref.reader, *neu.reader);
  const fs::path diff_dir = fs::path(o.out_dir) / "diff" / safeName(id);
  if (o.log) *o.log << "compare " << id << ": " << ref.reader->frameCount() << " frames\n";
  forEachFramePair(ref, neu, o, [&](int k, double t, vtkImageData* a, vtkImageData* b, vtkImageData* d, double e) {
    FrameDifference f;
    f.frame = k;
    f.time_s = t;
    f.error = e;
    if (e > o.threshold) {
      ++rc.frames_over_threshold;
      fs::create_directories(diff_dir);
      f.diff_png = (diff_dir / render::frameFileName(k)).string();
      render::writePng(sideBySide(a, b, d, id + "  t = " + fmt(t * 1e6, 4) + " us", e), f.diff_png);
    }
    if (rc.max_image_error_frame < 0 || e > rc.max_image_error) {
      rc.max_image_error = e;
      rc.max_image_error_frame = k;
      rc.max_image_error_time_s = t;
    }
    rc.frames.push_back(f);
  });
  rc.images_pass = rc.frames_over_threshold == 0;
  const io::ForceSeries fa = ref.reader->readForces(), fb = neu.reader->readForces();
  const auto sa = ref.reader->readSummary(), sb = neu.reader->readSummary();
  rc.F_c = compareForce("F_c", true, fa, fb, sa, sb, o.force_rtol);
  rc.F_t = compareForce("F_t", false, fa, fb, sa, sb, o.force_rtol);
  return rc;
}

CompareReport compare(const std::string& ref, const std::string& neu, const CompareOptions& o) {
  CompareReport report;
  report.ref = ref;
  report.new_ = neu;
  report.threshold = o.threshold;
  report.force_rtol = o.force_rtol;
  report.color_mode = o.color_mode;
  report.width_px = o.width_px;
  report.height_px = o.height_px;
  const std::string kind_ref = classifyCompareInput(ref, "REF");
  const std::string kind_new = classifyCompareInput(neu, "NEW");
  if (kind_ref != kind_new)
    throw CompareInputError("cannot compare a " + kind_ref + " with a " + kind_new + ": REF " + ref + " is a " +
                            kind_ref + ", NEW " + neu + " is a " + kind_new);
  report.kind = kind_ref;
  fs::create_directories(o.out_dir);
  if (report.kind == "run") {
    report.runs.push_back(compareRunFiles("run", runFileOf(ref), runFileOf(neu), o));
  } else {
    const auto ids_ref = studyCaseIds(ref), ids_new = studyCaseIds(neu);
    const std::set<std::string> set_ref(ids_ref.begin(), ids_ref.end()), set_new(ids_new.begin(), ids_new.end());
    for (const auto& id : ids_ref)
      if (!set_new.count(id)) report.only_in_ref.push_back(id);
    for (const auto& id : ids_new)
      if (!set_ref.count(id)) report.only_in_new.push_back(id);
    for (const auto& id : ids_ref) {
      if (!set_new.count(id)) continue;
      const std::string a = (fs::path(ref) / "cases" / id / "run.h5").string();
      const std::string b = (fs::path(neu) / "cases" / id / "run.h5").string();
      try {
        report.runs.push_back(compareRunFiles(id, a, b, o));
      } catch (const CompareInputError& e) {
        RunComparison rc;
        rc.id = id;
        rc.ref_path = a;
        rc.new_path = b;
        rc.problem = e.what();
        rc.bad_input = true;
        report.runs.push_back(rc);
        if (o.log) *o.log << "compare " << id << ": " << e.what() << '\n';
      }
    }
  }
  if (o.movie) makeFlipbook(report, o);
  return report;
}

void writeCompareReportMarkdown(const CompareReport& r, const std::string& path) {
  std::ofstream md(path);
  if (!md) throw std::runtime_error("cannot write " + path);
  md << "# chipdem compare: " << (r.pass() ? "PASS" : "FAIL") << "\n\n";
  md << "- REF: `" << r.ref << "`\n- NEW: `" << r.new_ << "`\n- kind: " << r.kind << "\n";
  md << "- frames: colour mode `" << r.color_mode << "`, " << r.width_px << "x" << r.height_px
     << ", image threshold " << fmt(r.threshold) << " (vtkImageDifference thresholded error)\n";
  md << "- forces: relative tolerance " << fmt(r.force_rtol) << " (steady-state means; series: max |NEW - REF| / max |REF|)\n";
  if (!r.movie.empty()) md << "- flip-book of the worst run: `" << fs::path(r.movie).filename().string() << "`\n";
  md << "\n| run | result | frames over threshold | largest image difference | at t (us) | frame | F_c mean REF / NEW (N/mm) | F_c mean rel | F_c series rel | F_t mean REF / NEW (N/mm) | F_t mean rel | F_t series rel |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.runs) {
    if (!c.problem.empty()) {
      md << "| " << c.id << " | " << (c.bad_input ? "UNMATCHED" : "FAIL") << " | " << c.problem
         << " | | | | | | | | | |\n";
      continue;
    }
    md << "| " << c.id << " | " << (c.pass() ? "pass" : "FAIL") << " | " << c.frames_over_threshold << " / "
       << c.frames.size() << " | " << fmt(c.max_image_error, 4) << " | " << fmt(c.max_image_error_time_s * 1e6, 4)
       << " | " << c.max_image_error_frame << " | " << fmt(c.F_c.ref_mean_N_per_mm, 4) << " / "
       << fmt(c.F_c.new_mean_N_per_mm, 4) << " | " << fmt(c.F_c.mean_rel_diff, 3) << " | "
       << fmt(c.F_c.series_rel_diff, 3) << " | " << fmt(c.F_t.ref_mean_N_per_mm, 4) << " / "
       << fmt(c.F_t.new_mean_N_per_mm, 4) << " | " << fmt(c.F_t.mean_rel_diff, 3) << " | "
       << fmt(c.F_t.series_rel_diff, 3) << " |\n";
  }
  for (const auto& id : r.only_in_ref) md << "\nCase `" << id << "` is only in REF.\n";
  for (const auto& id : r.only_in_new) md << "\nCase `" << id << "` is only in NEW.\n";
  for (const auto& c : r.runs) {
    if (c.pass() || !c.problem.empty()) continue;
    md << "\n## " << c.id << "\n\n";
    if (c.frames_over_threshold > 0) {
      md << "Frames over the image threshold (REF | NEW | difference):\n\n";
      for (const auto& f : c.frames)
        if (!f.diff_png.empty())
          md << "- frame " << f.frame << ", t = " << fmt(f.time_s * 1e6, 4) << " us: error " << fmt(f.error, 4)
             << ", `" << fs::relative(f.diff_png, fs::path(path).parent_path()).string() << "`\n";
    }
    for (const auto* f : {&c.F_c, &c.F_t})
      if (!f->pass)
        md << "\n" << f->name << " differs: steady-state mean " << fmt(f->ref_mean_N_per_mm, 4) << " -> "
           << fmt(f->new_mean_N_per_mm, 4) << " N/mm (" << fmt(100 * f->mean_rel_diff, 3)
           << " %); largest series difference " << fmt(f->series_max_abs_diff_N_per_mm, 4) << " N/mm at t = "
           << fmt(f->series_max_abs_diff_time_s * 1e6, 4) << " us (" << fmt(100 * f->series_rel_diff, 3)
           << " % of max |REF|)\n";
  }
}

void writeCompareReportJson(const CompareReport& r, const std::string& path) {
  std::ofstream js(path);
  if (!js) throw std::runtime_error("cannot write " + path);
  auto force = [](const ForceDifference& f) {
    std::ostringstream s;
    s << "{\"ref_mean_N_per_mm\": " << jsonNumber(f.ref_mean_N_per_mm)
      << ", \"new_mean_N_per_mm\": " << jsonNumber(f.new_mean_N_per_mm)
      << ", \"mean_rel_diff\": " << jsonNumber(f.mean_rel_diff)
      << ", \"series_max_abs_diff_N_per_mm\": " << jsonNumber(f.series_max_abs_diff_N_per_mm)
      << ", \"series_max_abs_diff_time_s\": " << jsonNumber(f.series_max_abs_diff_time_s)
      << ", \"series_rel_diff\": " << jsonNumber(f.series_rel_diff) << ", \"pass\": " << (f.pass ? "true" : "false")
      << "}";
    return s.str();
  };
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + jsonString(v[i]);
    return s + "]";
  };
  js << "{\n  \"format\": \"chipdem-compare\",\n  \"format_version\": 1,\n";
  js << "  \"pass\": " << (r.pass() ? "true" : "false") << ",\n";
  js << "  \"kind\": " << jsonString(r.kind) << ",\n  \"ref\": " << jsonString(r.ref)
     << ",\n  \"new\": " << jsonString(r.new_) << ",\n";
  js << "  \"threshold\": " << jsonNumber(r.threshold) << ",\n  \"force_rtol\": " << jsonNumber(r.force_rtol)
     << ",\n  \"color_mode\": " << jsonString(r.color_mode) << ",\n  \"width_px\": " << r.width_px
     << ",\n  \"height_px\": " << r.height_px << ",\n";
  js << "  \"movie\": " << (r.movie.empty() ? "null" : jsonString(r.movie)) << ",\n";
  js << "  \"only_in_ref\": " << list(r.only_in_ref) << ",\n  \"only_in_new\": " << list(r.only_in_new) << ",\n";
  js << "  \"runs\": [";
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const auto& c = r.runs[i];
    js << (i ? "," : "") << "\n    {\"id\": " << jsonString(c.id) << ", \"pass\": " << (c.pass() ? "true" : "false")
       << ", \"ref\": " << jsonString(c.ref_path) << ", \"new\": " << jsonString(c.new_path);
    if (!c.problem.empty()) {
      js << ", \"problem\": " << jsonString(c.problem) << ", \"bad_input\": " << (c.bad_input ? "true" : "false")
         << "}";
      continue;
    }
    js << ",\n     \"frames\": " << c.frames.size() << ", \"frames_over_threshold\": " << c.frames_over_threshold
       << ", \"max_image_error\": " << jsonNumber(c.max_image_error)
       << ", \"max_image_error_frame\": " << c.max_image_error_frame
       << ", \"max_image_error_time_s\": " << jsonNumber(c.max_image_error_time_s)
       << ", \"images_pass\": " << (c.images_pass ? "true" : "false") << ",\n     \"F_c\": " << force(c.F_c)
       << ",\n     \"F_t\": " << force(c.F_t) << ",\n     \"frame_errors\": [";
    for (std::size_t k = 0; k < c.frames.size(); ++k) {
      const auto& f = c.frames[k];
      js << (k ? ", " : "") << "{\"frame\": " << f.frame << ", \"time_s\": " << jsonNumber(f.time_s)
         << ", \"error\": " << jsonNumber(f.error);
      if (!f.diff_png.empty()) js << ", \"diff_png\": " << jsonString(f.diff_png);
      js << "}";
    }
    js << "]}";
  }
  js << "\n  ]\n}\n";
}

ExitCode compareCommand(const std::string& ref, const std::string& neu, const CompareOptions& options,
                        std::ostream& out, std::ostream& err) {
  if (!(options.threshold >= 0) || !(options.force_rtol >= 0)) {
    err << "compare: --threshold and --force-rtol must be >= 0\n";
    return kExitBadInput;
  }
  CompareReport report;
  try {
    report = compare(ref, neu, options);
  } catch (const CompareInputError& e) {
    err << "compare: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const render::RenderInputError& e) {
    err << "compare: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const io::RunFileError& e) {
    err << "compare: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "compare: cannot write outputs: " << e.what() << '\n';
    return kExitIoError;
  }
  const std::string md = (fs::path(options.out_dir) / "report.md").string();
  const std::string js = (fs::path(options.out_dir) / "report.json").string();
  try {
    writeCompareReportMarkdown(report, md);
    writeCompareReportJson(report, js);
  } catch (const std::exception& e) {
    err << "compare: " << e.what() << '\n';
    return kExitIoError;
  }
  for (const auto& c : report.runs) {
    if (!c.problem.empty()) {
      out << c.id << ": " << c.problem << '\n';
      continue;
    }
    out << c.id << ": " << (c.pass() ? "pass" : "FAIL") << ", largest image difference "
        << fmt(c.max_image_error, 4) << " at t = " << fmt(c.max_image_error_time_s * 1e6, 4) << " us (frame "
        << c.max_image_error_frame << "), " << c.frames_over_threshold << " frame(s) over " << fmt(options.threshold)
        << "; F_c mean " << fmt(100 * c.F_c.mean_rel_diff, 3) << " %, series " << fmt(100 * c.F_c.series_rel_diff, 3)
        << " %; F_t mean " << fmt(100 * c.F_t.mean_rel_diff, 3) << " %, series "
        << fmt(100 * c.F_t.series_rel_diff, 3) << " %\n";
  }
  for (const auto& id : report.only_in_ref) out << id << ": only in REF\n";
  for (const auto& id : report.only_in_new) out << id << ": only in NEW\n";
  out << (report.pass() ? "PASS" : "FAIL") << ": " << md << '\n';
  if (report.badInput()) {
    err << "compare: some cases could not be matched (see " << md << ")\n";
    return kExitBadInput;
  }
  return report.pass() ? kExitOk : kExitDiffers;
}

}  // namespace chipdem::studies
