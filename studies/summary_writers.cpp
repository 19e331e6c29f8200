// summary.csv and summary.h5 from the column table.
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/io/hdf5_handles.h"
#include "engine/scene/number_format.h"
#include "studies/summary_columns.h"

namespace chipdem::studies {

namespace {

using Row = SummaryRow;

// A completed case always has its results (rows built in code may not set has_results).
bool noResults(const Row& row) { return !row.has_results && row.status != "completed"; }

// A result of the case's run: empty where the case has none (missing, killed) or it is NaN.
SummaryColumn realColumn(const StudySummary& s, const std::string& name, double Row::*field) {
  SummaryColumn column{name, SummaryColumn::Kind::kReal, {}, {}, {}, false, {}};
  column.nan_as_empty = true;
  for (const Row& row : s.rows) {
    column.real.push_back(row.*field);
    column.empty.push_back(noResults(row));
  }
  return column;
}

// Recorded beside the run (not in it): empty only where it is NaN.
SummaryColumn caseColumn(const StudySummary& s, const std::string& name, double Row::*field) {
  SummaryColumn column{name, SummaryColumn::Kind::kReal, {}, {}, {}, false, {}};
  column.nan_as_empty = true;
  for (const Row& row : s.rows) column.real.push_back(row.*field);
  return column;
}

// Simulated minus measured: empty where no measured point matches or the case did not complete.
SummaryColumn measuredDifferenceColumn(const StudySummary& s, const std::string& name, double (Row::*difference)() const) {
  SummaryColumn column{name, SummaryColumn::Kind::kReal, {}, {}, {}, false, {}};
  column.nan_as_empty = true;
  for (const Row& row : s.rows) column.real.push_back((row.*difference)());
  return column;
}

SummaryColumn integerColumn(const StudySummary& s, const std::string& name, std::int64_t Row::*field) {
  SummaryColumn column{name, SummaryColumn::Kind::kInteger, {}, {}, {}, false, {}};
  for (const Row& row : s.rows) {
    column.integer.push_back(row.*field);
    column.empty.push_back(noResults(row));
  }
  return column;
}

SummaryColumn textColumn(const StudySummary& s, const std::string& name, std::string Row::*field) {
  SummaryColumn column{name, SummaryColumn::Kind::kText, {}, {}, {}, false, {}};
  for (const Row& row : s.rows) column.text.push_back(row.*field);
  return column;
}

// A swept key: numbers when every value is one, else the values as the study wrote them.
SummaryColumn parameterColumn(const StudySummary& s, std::size_t k) {
  SummaryColumn column{s.parameter_keys[k], SummaryColumn::Kind::kReal, {}, {}, {}, false, {}};
  for (const Row& row : s.rows) {
    column.real.push_back(row.parameter_value[k]);
    column.text.push_back(row.parameter_text[k]);
    if (std::isnan(row.parameter_value[k])) column.kind = SummaryColumn::Kind::kText;
  }
  if (column.kind == SummaryColumn::Kind::kReal) column.text.clear();
  else column.real.clear();
  return column;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

void writeTextDataset(hid_t group, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> buffer(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) values[i].copy(buffer.data() + i * width, values[i].size());
  h5::Handle type(h5::check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  h5::check(H5Tset_size(type, width), "set string size", name);
  h5::check(H5Tset_strpad(type, H5T_STR_NULLTERM), "set string padding", name);
  const hsize_t n = values.size();
  h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), "create dataspace"), H5Sclose);
  h5::Handle set(h5::check(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           "create dataset " + name),
                 H5Dclose);
  if (n) h5::check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), "write", name);
}

void writeNumberDataset(hid_t group, const std::string& name, hid_t file_type, hid_t memory_type, const void* data,
                        hsize_t n) {
  h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), "create dataspace"), H5Sclose);
  h5::Handle set(h5::check(H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           "create dataset " + name),
                 H5Dclose);
  if (n) h5::check(H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write", name);
}

void writeColumn(hid_t group, const SummaryColumn& column) {
  switch (column.kind) {
    case SummaryColumn::Kind::kText: writeTextDataset(group, column.name, column.text); break;
    case SummaryColumn::Kind::kReal:
      writeNumberDataset(group, column.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, column.real.data(), column.real.size());
      break;
    case SummaryColumn::Kind::kInteger:
      writeNumberDataset(group, column.name, H5T_STD_I64LE, H5T_NATIVE_INT64, column.integer.data(),
                         column.integer.size());
      break;
  }
}

// Written beside the target and renamed: a reader never sees half a summary.
std::string temporaryFor(const std::string& path) { return path + ".tmp"; }
void commit(const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporaryFor(path), path, ec);
  if (ec) throw h5::IoError("cannot write '" + path + "': " + ec.message());
}

}  // namespace

std::string SummaryColumn::cell(std::size_t r) const {
  if (r < empty.size() && empty[r]) return "";
  switch (kind) {
    case Kind::kText: return csvField(text[r]);
    case Kind::kReal: return nan_as_empty && std::isnan(real[r]) ? "" : formatShortest(real[r]);
    case Kind::kInteger: return std::to_string(integer[r]);
  }
  return "";
}

std::vector<SummaryColumn> summaryTable(const StudySummary& s) {
  std::vector<SummaryColumn> t;
  t.push_back(textColumn(s, "case_id", &Row::case_id));
  for (std::size_t k = 0; k < s.parameter_keys.size(); ++k) t.push_back(parameterColumn(s, k));
  t.push_back(textColumn(s, "status", &Row::status));
  t.push_back(realColumn(s, "F_c_mean_N_per_mm", &Row::mean_F_c_N_per_mm));
  t.push_back(realColumn(s, "F_c_std_N_per_mm", &Row::std_F_c_N_per_mm));
  t.push_back(realColumn(s, "F_t_mean_N_per_mm", &Row::mean_F_t_N_per_mm));
  t.push_back(realColumn(s, "F_t_std_N_per_mm", &Row::std_F_t_N_per_mm));
  t.push_back(realColumn(s, "F_c_sem_N_per_mm", &Row::sem_F_c_N_per_mm));
  t.push_back(realColumn(s, "F_t_sem_N_per_mm", &Row::sem_F_t_N_per_mm));
  t.push_back(realColumn(s, "cut_length_done_mm", &Row::cut_length_done_mm));
  t.push_back(textColumn(s, "stop_reason", &Row::stop_reason));
  if (s.compared_with_measured) {
    t.push_back(measuredDifferenceColumn(s, "F_c_minus_measured_N_per_mm", &Row::F_c_minus_measured_N_per_mm));
    t.push_back(measuredDifferenceColumn(s, "F_t_minus_measured_N_per_mm", &Row::F_t_minus_measured_N_per_mm));
  }
  t.push_back(integerColumn(s, "bonds_broken", &Row::bonds_broken));
  t.push_back(integerColumn(s, "bonds_broken_fibre", &Row::bonds_broken_fibre));
  t.push_back(integerColumn(s, "bonds_broken_matrix", &Row::bonds_broken_matrix));
  t.push_back(integerColumn(s, "bonds_broken_interface", &Row::bonds_broken_interface));
  t.push_back(integerColumn(s, "bonds_broken_tensile", &Row::bonds_broken_tensile));
  t.push_back(integerColumn(s, "bonds_broken_shear", &Row::bonds_broken_shear));
  t.push_back(integerColumn(s, "chip_particles", &Row::chip_particles));
  t.push_back(realColumn(s, "chip_area_mm2", &Row::chip_area_mm2));
  t.push_back(realColumn(s, "subsurface_damage_depth_um", &Row::subsurface_damage_um));
  t.push_back(integerColumn(s, "particles", &Row::particles));
  t.push_back(integerColumn(s, "steps", &Row::steps));
  t.push_back(integerColumn(s, "active_particle_steps", &Row::active_particle_steps));
  t.push_back(realColumn(s, "wall_time_s", &Row::wall_time_s));
  t.push_back(caseColumn(s, "cpu_time_s", &Row::cpu_time_s));
  t.push_back(realColumn(s, "particle_steps_per_s", &Row::particle_steps_per_s));
  t.push_back(realColumn(s, "energy_balance_error", &Row::energy_balance_error));
  t.push_back(textColumn(s, "message", &Row::message));
  return t;
}

std::vector<std::string> summaryColumns(const StudySummary& summary) {
  std::vector<std::string> names;
  for (const SummaryColumn& column : summaryTable(summary)) names.push_back(column.name);
  return names;
}

void writeSummaryCsv(const StudySummary& summary, const std::string& path) {
  const std::vector<SummaryColumn> table = summaryTable(summary);
  {
    std::ofstream out(temporaryFor(path), std::ios::trunc);
    for (std::size_t c = 0; c < table.size(); ++c) out << (c ? "," : "") << table[c].name;
    out << "\n";
    for (std::size_t r = 0; r < summary.rows.size(); ++r) {
      for (std::size_t c = 0; c < table.size(); ++c) out << (c ? "," : "") << table[c].cell(r);
      out << "\n";
    }
    if (!out.flush()) throw h5::IoError("cannot write '" + path + "'");
  }
  commit(path);
}

void writeSummaryH5(const StudySummary& summary, const std::string& path) {
  {
    h5::Handle file(h5::check(H5Fcreate(temporaryFor(path).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                              "create " + path),
                    H5Fclose);
    h5::writeAttribute(file, "format", std::string("chipdem-study"));
    h5::writeAttribute(file, "format_version", 1L);
    h5::writeAttribute(file, "study", summary.study_name);
    h5::writeAttribute(file, "cases", static_cast<long>(summary.rows.size()));
    h5::Handle cases = h5::createGroup(file, "cases");
    for (const SummaryColumn& column : summaryTable(summary)) writeColumn(cases, column);
  }
  commit(path);
}

}  // namespace chipdem::studies
