#include "render_test_support.h"

#include <hdf5.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "render/frame_renderer.h"
#include "render/image_compose.h"

namespace chipdem::render::testing {

namespace fs = std::filesystem;

std::string outputDir() {
  const std::string d = CHIPDEM_RENDER_TEST_OUT;
  fs::create_directories(d);
  return d;
}

RemoveAtExit::~RemoveAtExit() {
  std::error_code ec;
  fs::remove(path, ec);
}

bool regenerateBaselines() {
  const char* v = std::getenv("CHIPDEM_REGENERATE_BASELINES");
  return v && std::string(v) == "1";
}

double imageError(vtkImageData* a, vtkImageData* b, vtkSmartPointer<vtkImageData>* diff) {
  return imageDifference(a, b, diff);
}

ImageComparison compareWithBaseline(vtkImageData* image, const std::string& name) {
  ImageComparison r;
  const fs::path baseline = fs::path(CHIPDEM_BASELINE_DIR) / (name + ".png");
  if (regenerateBaselines()) {
    writePng(image, baseline.string());
    r.same = true;
    r.message = "regenerated " + baseline.string();
    return r;
  }
  const fs::path rendered = fs::path(outputDir()) / (name + ".rendered.png");
  const fs::path diffPath = fs::path(outputDir()) / (name + ".diff.png");
  if (!fs::exists(baseline)) {
    writePng(image, rendered.string());
    r.message = "baseline " + baseline.string() + " missing; rendered image: " + rendered.string() +
                " (CHIPDEM_REGENERATE_BASELINES=1 creates it)";
    return r;
  }
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(baseline.string().c_str());
  reader->Update();
  vtkImageData* base = reader->GetOutput();
  int* bd = base->GetDimensions();
  int* id = image->GetDimensions();
  if (bd[0] != id[0] || bd[1] != id[1] || base->GetNumberOfScalarComponents() !=
                                              image->GetNumberOfScalarComponents()) {
    writePng(image, rendered.string());
    r.message = "size/components differ from baseline " + baseline.string() + "; rendered: " +
                rendered.string();
    return r;
  }
  vtkSmartPointer<vtkImageData> diff;
  r.error = imageError(image, base, &diff);
  r.same = r.error <= kImageDiffThreshold;
  if (!r.same) {
    writePng(image, rendered.string());
    writePng(diff, diffPath.string());
    r.message = "image differs from " + baseline.string() + ": thresholded error " +
                std::to_string(r.error) + " > kImageDiffThreshold " +
                std::to_string(kImageDiffThreshold) + "; rendered: " + rendered.string() +
                "; difference: " + diffPath.string();
  }
  return r;
}

const SyntheticRun& testScene() {
  static const SyntheticRun scene = makeSyntheticCut();
  return scene;
}

// ---- run.h5 writer (test only; the engine has its own) --------------------------------------
namespace {
struct H {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H() {
    if (id >= 0) close(id);
  }
};

void attrDouble(hid_t loc, const char* name, const double* v, hsize_t n = 1) {
  H space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  H a{H5Acreate2(loc, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  H5Awrite(a.id, H5T_NATIVE_DOUBLE, v);
}
void attrDouble1(hid_t loc, const char* name, double v) { attrDouble(loc, name, &v); }
void attrInt(hid_t loc, const char* name, long long v, hid_t type = H5T_STD_I64LE) {
  H space{H5Screate(H5S_SCALAR), H5Sclose};
  H a{H5Acreate2(loc, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  H5Awrite(a.id, H5T_NATIVE_LLONG, &v);
}
void attrString(hid_t loc, const char* name, const std::string& s) {
  H type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  H space{H5Screate(H5S_SCALAR), H5Sclose};
  H a{H5Acreate2(loc, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  const char* p = s.c_str();
  H5Awrite(a.id, type.id, &p);
}
template <class T>
void dataset(hid_t loc, const char* name, hid_t fileType, hid_t memType, const T* data, hsize_t n,
             hsize_t cols = 0) {
  hsize_t dims[2] = {n, cols};
  H space{H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose};
  H d{H5Dcreate2(loc, name, fileType, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (n) H5Dwrite(d.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
}
void f64(hid_t loc, const char* name, const std::vector<double>& v) {
  dataset(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size());
}
void vec2(hid_t loc, const char* name, const std::vector<io::Vec2d>& v) {
  dataset(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data()->data(), v.size(), 2);
}
H group(hid_t loc, const char* name) {
  return H{H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
}
}  // namespace

void writeRunFile(const std::string& path, const SyntheticRun& s, int frames) {
  H file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw std::runtime_error("cannot create " + path);
  attrString(file.id, "format", "chipdem-run");
  attrInt(file.id, "format_version", 1, H5T_STD_I32LE);
  attrString(file.id, "program_version", "test");
  {
    H g = group(file.id, "scene");
    attrString(g.id, "source", "<test>");
    attrString(g.id, "preset", "test");
    const std::string toml = "[probes]\nsteady_state_start_fraction = 0.5\n";
    H type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, H5T_VARIABLE);
    H space{H5Screate(H5S_SCALAR), H5Sclose};
    H d{H5Dcreate2(g.id, "resolved_toml", type.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose};
    const char* p = toml.c_str();
    H5Dwrite(d.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  }
  const io::RunGeometry& geo = s.run.geometry;
  {
    H g = group(file.id, "geometry");
    attrDouble1(g.id, "workpiece_width_m", geo.workpiece_width_m);
    attrDouble1(g.id, "workpiece_height_m", geo.workpiece_height_m);
    attrDouble1(g.id, "thickness_m", geo.thickness_m);
    attrDouble1(g.id, "machined_surface_y_m", geo.machined_surface_y_m);
    attrDouble1(g.id, "depth_of_cut_m", geo.depth_of_cut_m);
    attrDouble1(g.id, "cut_length_m", geo.cut_length_m);
    attrDouble1(g.id, "disc_diameter_m", geo.disc_diameter_m);
    attrDouble1(g.id, "fibre_orientation_deg", geo.fibre_orientation_deg);
    attrDouble1(g.id, "rake_angle_deg", geo.rake_angle_deg);
    attrDouble1(g.id, "clearance_angle_deg", geo.clearance_angle_deg);
    attrDouble1(g.id, "edge_radius_m", geo.edge_radius_m);
    attrDouble1(g.id, "cutting_speed_m_per_s", geo.cutting_speed_m_per_s);
    attrDouble1(g.id, "time_step_s", geo.time_step_s);
  }
  const std::size_t n = s.run.particleCount();
  {
    H g = group(file.id, "particles");
    f64(g.id, "radius_m", s.run.radius_m);
    dataset(g.id, "kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.run.kind.data(), n);
    dataset(g.id, "clamped", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.run.clamped.data(), n);
    vec2(g.id, "initial_position_m", s.run.initial_position_m);
  }
  const int samples = 50;
  {
    H g = group(file.id, "tool");
    vec2(g.id, "outline_m", s.run.tool_outline_m);
    std::vector<double> t(samples);
    std::vector<double> px(samples), py(samples);
    for (int i = 0; i < samples; ++i) {
      t[i] = i * 1e-6;
      px[i] = s.frame.tool_position_m[0] + i * 1e-6 * geo.cutting_speed_m_per_s;
      py[i] = s.frame.tool_position_m[1];
    }
    f64(g.id, "time_s", t);
    f64(g.id, "position_x_m", px);
    f64(g.id, "position_y_m", py);
    H c = group(g.id, "contour");
    std::vector<double> sm, pn, sh, ab;
    for (int i = 0; i < 21; ++i) {
      const double x = (i - 8) * 2e-6;
      sm.push_back(x);
      pn.push_back(800 * std::exp(-std::fabs(x) / 6e-6));
      sh.push_back(0.3 * pn.back());
      ab.push_back(50 * std::exp(-std::fabs(x + 2e-6) / 5e-6));
    }
    f64(c.id, "s_m", sm);
    f64(c.id, "normal_pressure_MPa", pn);
    f64(c.id, "shear_stress_MPa", sh);
    f64(c.id, "abrasion_index_J_per_m2", ab);
  }
  {
    H g = group(file.id, "frames");
    attrInt(g.id, "count", frames, H5T_STD_I32LE);
    for (int k = 0; k < frames; ++k) {
      char name[16];
      std::snprintf(name, sizeof name, "%06d", k);
      H fr = group(g.id, name);
      const double dx = k * 5e-6;
      attrDouble1(fr.id, "time_s", s.frame.time_s + k * 2.5e-6);
      attrInt(fr.id, "step", s.frame.step + k * 2500);
      attrDouble1(fr.id, "cut_length_m", s.frame.cut_length_m + dx);
      attrDouble1(fr.id, "F_c_N_per_mm", s.frame.F_c_N_per_mm + k);
      attrDouble1(fr.id, "F_t_N_per_mm", s.frame.F_t_N_per_mm - k);
      const double tp[2] = {s.frame.tool_position_m[0] + dx, s.frame.tool_position_m[1]};
      attrDouble(fr.id, "tool_position_m", tp, 2);
      std::vector<io::Vec2d> pos = s.frame.position_m;
      vec2(fr.id, "position_m", pos);
      f64(fr.id, "rotation_rad", s.frame.rotation_rad);
      dataset(fr.id, "velocity_m_per_s", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT,
              s.frame.velocity_m_per_s.data()->data(), n, 2);
      dataset(fr.id, "damage", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, s.frame.damage.data(), n);
      dataset(fr.id, "stress_MPa", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, s.frame.stress_MPa.data(), n);
    }
  }
  {
    H g = group(file.id, "bonds");
    const std::size_t m = s.bonds.size();
    dataset(g.id, "i", H5T_STD_I32LE, H5T_NATIVE_INT32, s.bonds.i.data(), m);
    dataset(g.id, "j", H5T_STD_I32LE, H5T_NATIVE_INT32, s.bonds.j.data(), m);
    dataset(g.id, "type", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.bonds.type.data(), m);
    f64(g.id, "broken_time_s", s.bonds.broken_time_s);
    dataset(g.id, "failure_mode", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.bonds.failure_mode.data(), m);
  }
  {
    H g = group(file.id, "forces");
    std::vector<double> t, c, fc, ft;
    for (int i = 0; i < samples; ++i) {
      t.push_back(i * 1e-6);
      c.push_back(i * 2e-3);
      const double ramp = std::min(1.0, i / 15.0);
      fc.push_back(40 * ramp + 4 * std::sin(i * 0.9));
      ft.push_back(12 * ramp + 2 * std::cos(i * 1.3));
    }
    f64(g.id, "time_s", t);
    f64(g.id, "cut_length_mm", c);
    f64(g.id, "F_c_N_per_mm", fc);
    f64(g.id, "F_t_N_per_mm", ft);
  }
  {
    H g = group(file.id, "summary");
    attrString(g.id, "status", "completed");
    attrString(g.id, "message", "");
    attrDouble1(g.id, "mean_F_c_N_per_mm", 40.1);
    attrDouble1(g.id, "std_F_c_N_per_mm", 2.8);
    attrDouble1(g.id, "mean_F_t_N_per_mm", 12.0);
    attrDouble1(g.id, "std_F_t_N_per_mm", 1.4);
    attrInt(g.id, "bonds_broken", 123);
    attrInt(g.id, "particles", static_cast<long long>(n));
    attrDouble1(g.id, "simulated_time_s", 49e-6);
  }
}

}  // namespace chipdem::render::testing
