// chipdem side of the side-by-side comparison with LAMMPS (issue 6); driven by bench/compare-lammps.
//
//   chipdem_compare_granular prepare --n N --dir D [--seed S]
//       Builds a dense 2-D packing (triangular lattice, slightly compressed and perturbed, random
//       velocities and spins from a fixed seed, a ring of frozen discs as the wall) and writes
//       D/packing.data (LAMMPS data file, %.17g so it reads back bit-exact) and D/in.granular
//       (LAMMPS input with the same contact law, parameters, time step and skin).
//   chipdem_compare_granular run --dir D --steps S --threads T
//       Reads D/packing.data, runs S chipdem steps on T OpenMP threads (timed: the step loop
//       only, as LAMMPS's "Loop time"), prints one result line. --jitter EPS perturbs the
//       initial velocities by a relative EPS (to measure the chaotic spread of the results).
//   chipdem_compare_granular analyse --dump F
//       Measures a LAMMPS final dump (write_dump ... id type x y vx vy omegaz radius mass) with
//       the same code as `run` measures chipdem, prints one result line.
//
// Result line: key=value pairs: n, free, steps, threads, wall_s, ke, z (see measure()).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/geometry/cell_list.h"
#include "engine/integrator/simulation.h"
#include "engine/world/world.h"

namespace {

// The one problem definition; the LAMMPS input is generated from it.
struct Problem {
  double radius = 0.5e-3;        // m, monodisperse (so LAMMPS's single gamma_n fits every pair)
  double density = 1600;         // kg/m^3
  double thickness = 1.0e-3;     // m, out of plane (one diameter)
  double stiffness = 1.0e5;      // K, N/m
  double tangential_stiffness = 2.0 / 7.0 * 1.0e5;  // K_t, N/m
  double damping_ratio = 0.05;   // alpha
  double friction = 0.5;         // mu
  double time_step = 2.0e-7;     // s (about 1/40 of a binary contact's duration)
  double skin = 1.0e-4;          // m, 0.2 r, both codes rebuild at skin/2
  double compression = 0.0;      // lattice spacing = d (1 - compression)
  double perturbation = 2.0e-3;  // free discs displaced by up to +-perturbation*d in x and y
  double speed = 0.5;            // m/s, velocity components uniform in [-speed, speed]
  double mass() const { return density * M_PI * radius * radius * thickness; }
  // chipdem: F_damp = 2 alpha sqrt(K M_eq) v_n; LAMMPS: F_damp = m_eff gamma_n v_n with
  // m_eff = M_eq = m/2 for equal discs (no fix freeze), so gamma_n = 2 alpha sqrt(K / M_eq).
  double gammaN() const { return 2.0 * damping_ratio * std::sqrt(stiffness / (0.5 * mass())); }
};

struct Disc {
  double x, y, vx, vy, omega, radius, mass;
  int type;  // 1 free, 2 frozen wall
};

// Deterministic uniform in [0, 1) from the raw 64-bit generator (not std's distributions,
// whose output is implementation-defined).
struct Rng {
  std::uint64_t s;
  double uniform() {
    s += 0x9E3779B97F4A7C15ull;  // splitmix64
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double symmetric() { return 2.0 * uniform() - 1.0; }
};

std::vector<Disc> buildPacking(const Problem& pb, long target_n, std::uint64_t seed) {
  const double d = 2 * pb.radius, a = d * (1 - pb.compression), row = a * std::sqrt(3.0) / 2;
  // Square box: nx a = ny row.
  const long nx = std::max(4L, std::lround(std::sqrt(target_n * std::sqrt(3.0) / 2)));
  const long ny = std::max(4L, std::lround(static_cast<double>(target_n) / nx));
  Rng rng{seed};
  std::vector<Disc> discs;
  discs.reserve(nx * ny);
  for (long r = 0; r < ny; ++r)
    for (long c = 0; c < nx; ++c) {
      Disc q{(c + 0.5 * (r % 2)) * a, r * row, 0, 0, 0, pb.radius, pb.mass(), 1};
      // Outermost disc of every row and the first and last rows: a closed ring of frozen discs.
      if (r == 0 || r == ny - 1 || c == 0 || c == nx - 1) {
        q.type = 2;
      } else {
        q.x += pb.perturbation * d * rng.symmetric();
        q.y += pb.perturbation * d * rng.symmetric();
        q.vx = pb.speed * rng.symmetric();
        q.vy = pb.speed * rng.symmetric();
        q.omega = pb.speed / pb.radius * rng.symmetric();
      }
      discs.push_back(q);
    }
  return discs;
}

void writeLammps(const Problem& pb, const std::vector<Disc>& discs, const std::string& dir) {
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const Disc& q : discs) {
    xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x);
    ylo = std::min(ylo, q.y), yhi = std::max(yhi, q.y);
  }
  const double margin = 4 * pb.radius;
  {
    std::ofstream f(dir + "/packing.data");
    char buf[256];
    f << "chipdem granular comparison packing (chipdem_compare_granular prepare)\n\n"
      << discs.size() << " atoms\n2 atom types\n\n";
    std::snprintf(buf, sizeof buf, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n",
                  xlo - margin, xhi + margin, ylo - margin, yhi + margin, -pb.radius, pb.radius);
    f << buf << "\nAtoms # sphere\n\n";
    // The density column is overridden by `set ... density/disc` in the input (2-D mass).
    for (std::size_t k = 0; k < discs.size(); ++k) {
      const Disc& q = discs[k];
      std::snprintf(buf, sizeof buf, "%zu %d %.17g %.17g %.17g %.17g 0\n", k + 1, q.type,
                    2 * q.radius, pb.density, q.x, q.y);
      f << buf;
    }
    f << "\nVelocities\n\n";
    for (std::size_t k = 0; k < discs.size(); ++k) {
      const Disc& q = discs[k];
      std::snprintf(buf, sizeof buf, "%zu %.17g %.17g 0 0 0 %.17g\n", k + 1, q.vx, q.vy, q.omega);
      f << buf;
    }
    if (!f) throw std::runtime_error("cannot write " + dir + "/packing.data");
  }
  std::ofstream f(dir + "/in.granular");
  char buf[512];
  f << "# Generated by chipdem_compare_granular prepare: same problem as the chipdem run.\n"
       "# Run: lmp -var steps S -in in.granular\n"
       "units           si\n"
       "dimension       2\n"
       "atom_style      sphere\n"
       "boundary        f f p\n"
       "newton          off\n"
       "comm_modify     vel yes\n"
       "read_data       packing.data\n";
  // 2-D mass: pi r^2 (density * thickness), as chipdem's density * pi r^2 * thickness.
  std::snprintf(buf, sizeof buf, "set             type * density/disc %.17g\n",
                pb.density * pb.thickness);
  f << buf
    << "group           free type 1\n"
       "group           wall type 2\n";
  // Kn, Kt (force/distance), gamma_n (1/time, times m_eff), gamma_t = 0, xmu, dampflag = 0;
  // limit_damping: the normal force is clipped at zero as in chipdem's law.
  std::snprintf(buf, sizeof buf,
                "pair_style      gran/hooke/history %.17g %.17g %.17g 0 %.17g 0 limit_damping\n",
                pb.stiffness, pb.tangential_stiffness, pb.gammaN(), pb.friction);
  f << buf << "pair_coeff      * *\n";
  std::snprintf(buf, sizeof buf, "neighbor        %.17g bin\n", pb.skin);
  f << buf
    << "neigh_modify    delay 0 every 1 check yes\n"
       "# disc: moment of inertia 1/2 m r^2 as chipdem's; the wall ring is not integrated.\n"
       "fix             integrate free nve/sphere disc\n"
       "fix             plane all enforce2d\n";
  std::snprintf(buf, sizeof buf, "timestep        %.17g\n", pb.time_step);
  f << buf
    << "run             ${steps}\n"
       "write_dump      all custom final.dump id type x y vx vy omegaz radius mass modify sort id "
       "format float %.17g\n";
  if (!f) throw std::runtime_error("cannot write " + dir + "/in.granular");
}

// Reads the Atoms and Velocities sections back (the exact numbers LAMMPS reads).
std::vector<Disc> readLammpsData(const Problem& pb, const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::vector<Disc> discs;
  long n = -1;
  while (std::getline(f, line)) {
    if (line.find(" atoms") != std::string::npos && n < 0) {
      n = std::stol(line);
      discs.assign(n, Disc{0, 0, 0, 0, 0, 0, 0, 1});
    } else if (line.rfind("Atoms", 0) == 0 || line.rfind("Velocities", 0) == 0) {
      const bool atoms = line[0] == 'A';
      std::getline(f, line);  // blank
      for (long k = 0; k < n; ++k) {
        std::getline(f, line);
        std::istringstream s(line);
        long id;
        s >> id;
        Disc& q = discs.at(id - 1);
        if (atoms) {
          double diameter, density, z;
          s >> q.type >> diameter >> density >> q.x >> q.y >> z;
          q.radius = 0.5 * diameter;
          q.mass = pb.density * M_PI * q.radius * q.radius * pb.thickness;
        } else {
          double vz, wx, wy;
          s >> q.vx >> q.vy >> vz >> wx >> wy >> q.omega;
        }
        if (!s) throw std::runtime_error("bad line in " + path + ": " + line);
      }
    }
  }
  if (n <= 0) throw std::runtime_error("no atoms in " + path);
  return discs;
}

// LAMMPS final dump: "ITEM: ATOMS id type x y vx vy omegaz radius mass", sorted by id.
std::vector<Disc> readLammpsDump(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string line;
  long n = -1;
  std::vector<Disc> discs;
  while (std::getline(f, line)) {
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      std::getline(f, line);
      n = std::stol(line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (line != "ITEM: ATOMS id type x y vx vy omegaz radius mass")
        throw std::runtime_error("unexpected dump columns: " + line);
      discs.resize(n);
      for (long k = 0; k < n; ++k) {
        std::getline(f, line);
        std::istringstream s(line);
        long id;
        Disc q{};
        s >> id >> q.type >> q.x >> q.y >> q.vx >> q.vy >> q.omega >> q.radius >> q.mass;
        if (!s) throw std::runtime_error("bad dump line: " + line);
        discs.at(id - 1) = q;
      }
    }
  }
  if (n <= 0) throw std::runtime_error("no atoms in " + path);
  return discs;
}

// The measurement applied to both codes' final states:
//   ke: kinetic energy of the free discs, translation + rotation with I = 1/2 m r^2, J
//       (ke_rot: the rotational part);
//   z:  mean coordination number of the free discs: touching neighbours (|x_j - x_i| < r_i + r_j,
//       free or wall) per free disc.
struct Measure {
  long n = 0, free = 0;
  double ke = 0, ke_rot = 0, z = 0, mass_sum = 0;
};

Measure measure(const std::vector<Disc>& discs) {
  Measure m;
  m.n = static_cast<long>(discs.size());
  chipdem::StaggeredVector<double> x(m.n), y(m.n), r(m.n);
  for (long k = 0; k < m.n; ++k) {
    const Disc& q = discs[k];
    x[k] = q.x, y[k] = q.y, r[k] = q.radius;
    m.mass_sum += q.mass;
    if (q.type != 1) continue;
    ++m.free;
    const double rot = 0.5 * (0.5 * q.mass * q.radius * q.radius) * q.omega * q.omega;
    m.ke += 0.5 * q.mass * (q.vx * q.vx + q.vy * q.vy) + rot;
    m.ke_rot += rot;
  }
  long touching = 0;
  for (const auto& p : chipdem::findPairsLinkedCell(x, y, r, 0.0)) {
    const double dx = x[p.j] - x[p.i], dy = y[p.j] - y[p.i], rs = r[p.i] + r[p.j];
    if (dx * dx + dy * dy >= rs * rs) continue;
    touching += (discs[p.i].type == 1) + (discs[p.j].type == 1);
  }
  m.z = m.free ? static_cast<double>(touching) / m.free : 0;
  return m;
}

void printResult(const char* code, const Measure& m, long steps, int threads, double wall_s) {
  std::printf("code=%s n=%ld free=%ld steps=%ld threads=%d wall_s=%.6f ke=%.10e ke_rot=%.10e "
              "z=%.6f mass_sum=%.17g\n",
              code, m.n, m.free, steps, threads, wall_s, m.ke, m.ke_rot, m.z, m.mass_sum);
}

std::string option(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int k = 2; k + 1 < argc; ++k)
    if (argv[k] == "--" + name) return argv[k + 1];
  if (fallback.empty()) throw std::runtime_error("missing --" + name);
  return fallback;
}

int runChipdem(const Problem& pb, const std::string& dir, long steps, int threads,
               double jitter) {
  std::vector<Disc> discs = readLammpsData(pb, dir + "/packing.data");
  // --jitter eps: multiplies every free disc's initial velocity by (1 + eps u), u in [-1, 1):
  // the spread between such runs is the chaotic, statistical spread the physics check tolerates.
  Rng rng{12345};
  if (jitter != 0)
    for (Disc& q : discs) {
      q.vx *= 1 + jitter * rng.symmetric();
      q.vy *= 1 + jitter * rng.symmetric();
    }
  chipdem::World w;
  w.thickness = pb.thickness;
  for (const Disc& q : discs)
    w.particles.add(q.x, q.y, q.radius, pb.density, pb.thickness, chipdem::ParticleKind::Fibre);
  for (std::size_t k = 0; k < discs.size(); ++k) {
    if (discs[k].type == 2) {
      w.particles.setClamped(k, true);
      continue;
    }
    w.particles.vx[k] = discs[k].vx;
    w.particles.vy[k] = discs[k].vy;
    w.particles.omega[k] = discs[k].omega;
  }
  w.particle_contact = chipdem::ContactParams{pb.stiffness, pb.tangential_stiffness,
                                              pb.damping_ratio, pb.friction};
  w.finaliseBonds();
  omp_set_num_threads(threads);
  chipdem::Simulation sim(w, chipdem::SimulationParams{pb.time_step, 0.0, pb.skin, 0.5});
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps, [] { return true; });  // one team for the run
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<Disc> out = discs;
  const chipdem::ParticleArrays& p = w.particles;
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].x = p.x[k], out[k].y = p.y[k];
    out[k].vx = p.vx[k], out[k].vy = p.vy[k], out[k].omega = p.omega[k];
    out[k].mass = p.mass[k];
  }
  const Measure m = measure(out);
  const double engine_ke = sim.energy().kinetic;
  if (std::abs(engine_ke - m.ke) > 1e-9 * std::abs(m.ke))
    std::fprintf(stderr, "warning: engine kinetic energy %.10e differs from the measured %.10e\n",
                 engine_ke, m.ke);
  std::fprintf(stderr, "chipdem: %ld neighbour-list builds in %ld steps\n",
               sim.neighbourListBuilds(), steps);
  printResult("chipdem", m, steps, threads, wall_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::fprintf(stderr,
                   "usage: %s prepare --n N --dir D [--seed S] | run --dir D --steps S --threads T"
                   " | analyse --dump F\n",
                   argv[0]);
      return 2;
    }
    const std::string mode = argv[1];
    const Problem pb;
    if (mode == "prepare") {
      const long n = std::stol(option(argc, argv, "n", ""));
      const std::string dir = option(argc, argv, "dir", "");
      const auto seed = std::stoull(option(argc, argv, "seed", "20240606"));
      const std::vector<Disc> discs = buildPacking(pb, n, seed);
      writeLammps(pb, discs, dir);
      const Measure m = measure(discs);
      std::printf("prepared n=%ld free=%ld ke0=%.10e z0=%.6f gamma_n=%.10g mass=%.10g dt=%g "
                  "K=%g Kt=%g alpha=%g mu=%g skin=%g\n",
                  m.n, m.free, m.ke, m.z, pb.gammaN(), pb.mass(), pb.time_step, pb.stiffness,
                  pb.tangential_stiffness, pb.damping_ratio, pb.friction, pb.skin);
      return 0;
    }
    if (mode == "run")
      return runChipdem(pb, option(argc, argv, "dir", ""),
                        std::stol(option(argc, argv, "steps", "")),
                        std::stoi(option(argc, argv, "threads", "1")),
                        std::stod(option(argc, argv, "jitter", "0")));
    if (mode == "analyse") {
      const Measure m = measure(readLammpsDump(option(argc, argv, "dump", "")));
      printResult("lammps", m, 0, 0, 0);
      return 0;
    }
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chipdem_compare_granular: %s\n", e.what());
    return 1;
  }
}
