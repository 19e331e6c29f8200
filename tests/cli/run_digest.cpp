// chipdem_run_digest RUN.h5: one line per part of a run file with the FNV-1a 64 of its values'
// bytes (frames, forces, tool path and contour, bonds, failures, energy, the summary's results),
// so that scripts can tell two runs equal bit for bit. What depends on the machine's speed (wall
// time, particle-steps/s, the thread tuner's share) is left out. Exit 2 when the file does not read.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "engine/io/run_reader.h"

namespace {

struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    bytes(&n, sizeof n);
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
};

void print(const char* part, const Digest& d) { std::printf("%s %016llx\n", part, static_cast<unsigned long long>(d.h)); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: chipdem_run_digest RUN.h5\n");
    return 2;
  }
  try {
    const chipdem::io::RunReader r(argv[1]);
    Digest frames;
    for (int k = 0; k < r.frameCount(); ++k) {
      const auto f = r.readFrame(k);
      frames.value(f.time_s);
      frames.value(f.step);
      frames.value(f.cut_length_m);
      frames.value(f.F_c_N_per_mm);
      frames.value(f.F_t_N_per_mm);
      frames.value(f.tool_position_m);
      frames.add(f.position_m);
      frames.add(f.rotation_rad);
      frames.add(f.velocity_m_per_s);
      frames.add(f.damage);
      frames.add(f.stress_MPa);
    }
    std::printf("frames %d\n", r.frameCount());
    print("frame_data", frames);
    Digest forces;
    const auto fs = r.readForces();
    for (const auto* v : {&fs.time_s, &fs.cut_length_mm, &fs.F_c_N_per_mm, &fs.F_t_N_per_mm}) forces.add(*v);
    print("forces", forces);
    Digest tool;
    const auto path = r.readToolPath();
    tool.add(path.time_s);
    tool.add(path.position_m);
    const auto c = r.readToolContour();
    for (const auto* v : {&c.s_m, &c.normal_pressure_MPa, &c.shear_stress_MPa, &c.abrasion_index_J_per_m2}) tool.add(*v);
    print("tool", tool);
    Digest bonds;
    if (const auto b = r.readBonds()) {
      bonds.add(b->i);
      bonds.add(b->j);
      bonds.add(b->type);
      bonds.add(b->broken_time_s);
      bonds.add(b->failure_mode);
    }
    if (const auto f = r.readFailures()) {
      bonds.add(f->time_s);
      bonds.add(f->bond);
      bonds.add(f->mode);
      bonds.add(f->axial_stress_MPa);
      bonds.add(f->bending_stress_MPa);
      bonds.add(f->damage);
      bonds.add(f->tool_distance_um);
    }
    print("bonds_and_failures", bonds);
    Digest energy;
    if (const auto e = r.readEnergy())
      for (const auto* v : {&e->time_s, &e->kinetic_J_per_mm, &e->bond_J_per_mm, &e->contact_J_per_mm,
                            &e->damping_dissipated_J_per_mm, &e->friction_dissipated_J_per_mm,
                            &e->fracture_dissipated_J_per_mm, &e->tool_work_J_per_mm, &e->balance_error,
                            &e->outflow_J_per_mm, &e->boundary_spring_J_per_mm, &e->boundary_absorbed_J_per_mm})
        energy.add(*v);
    print("energy", energy);
    Digest summary;
    if (const auto s = r.readSummary()) {
      std::printf("status %s\n", s->status.c_str());
      for (double v : {s->mean_F_c_N_per_mm, s->std_F_c_N_per_mm, s->mean_F_t_N_per_mm, s->std_F_t_N_per_mm,
                       s->outflow_mass_kg_per_mm, s->outflow_energy_J_per_mm, s->boundary_absorbed_J_per_mm,
                       s->outflow_momentum_N_s_per_mm[0], s->outflow_momentum_N_s_per_mm[1],
                       s->fastest_outflow_m_per_s, s->time_step_s, s->simulated_time_s,
                       s->energy_balance_error, s->mass_scaling_factor})
        summary.value(v);
      for (std::int64_t v : {s->bonds_broken, s->bonds_broken_fibre, s->bonds_broken_matrix,
                             s->bonds_broken_interface, s->bonds_broken_tensile, s->bonds_broken_shear,
                             s->particles, s->bonds, s->steps, s->chip_particles, s->discs_outflow,
                             s->active_particle_steps})
        summary.value(v);
    } else {
      std::printf("status none\n");
    }
    print("summary", summary);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chipdem_run_digest: %s\n", e.what());
    return 2;
  }
}
