#include "engine/run/simulation.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/geometry/cell_list.h"
#include "engine/laws/beam_bond.h"
#include "engine/laws/bond_softening.h"
#include "engine/laws/hashin_failure.h"
#include "engine/run/diagnostics.h"
#include "engine/run/bond_state.h"
#include "engine/run/disc_stress.h"
#include "engine/run/parallel.h"

namespace chipdem {
namespace {

using Normal = LinearDashpotNormal;
using Tangential = IncrementalCoulombTangential;

double pairReducedMass(double a, double b) { return a * b / (a + b); }

// [lo, hi) of n for thread t of a team of `threads`: contiguous chunks in thread order, so
// whatever is gathered per chunk in thread order comes out in index order.
void chunkOf(long n, int t, int threads, long& lo, long& hi) {
  lo = n * t / threads;
  hi = n * (t + 1) / threads;
}

}  // namespace

double EnergySnapshot::balanceError(double initial_stored) const {
  const double work = tool_work + external_work;
  const double accounted = stored() + dissipated() - initial_stored;
  const double scale = std::max(std::abs(work), std::abs(accounted));
  if (scale <= 0) return 0;
  return std::abs(accounted - work) / scale;
}

Simulation::Simulation(World& world, const SimulationParams& params)
    : w_(world), params_(params) {
  const std::size_t n = w_.particles.size();
  if (w_.bond_offset.size() != n + 1) w_.finaliseBonds();
  w_.tool.spring.assign(n, 0.0);
  sizeThreadScratch();
  disc_stress_ = discStressNeeded(w_);
  if (disc_stress_) {
    for (auto* a : {&w_.particles.fibre_plane_normal_stress, &w_.particles.fibre_plane_shear_stress})
      a->resize(n, 0.0);
    bond_stress_transverse_.assign(n, 0.0);
    bond_stress_shear_.assign(n, 0.0);
  }
  sleep_ = SleepController(w_, params_.sleep, params_.time_step);
  buildActiveSets(w_, active_);
  rebuildPairs();
  rebuildToolCandidates();
  // Forces at t = 0 with a zero step: springs and energy accounts must not advance yet.
  const double dt = params_.time_step;
  params_.time_step = 0;
  computeForces(false);
  params_.time_step = dt;
}

SimulationState Simulation::saveState() const {
  SimulationState s;
  s.time = time_;
  s.steps = steps_;
  s.list_builds = list_builds_;
  s.x_at_build = x_at_build_;
  s.y_at_build = y_at_build_;
  s.fracture_dissipated = fracture_dissipated_;
  s.tool_work = tool_work_;
  s.external_work = external_work_;
  s.tool_friction_dissipated = tool_friction_dissipated_;
  s.tool_damping_dissipated = tool_damping_dissipated_;
  s.active_particle_steps = active_particle_steps_;
  s.softening_dissipated = softening_dissipated_;
  return s;
}

void Simulation::restoreState(const SimulationState& s) {
  const std::size_t n = w_.particles.size();
  if (s.x_at_build.size() != n || s.y_at_build.size() != n)
    throw std::invalid_argument("simulation state has " + std::to_string(s.x_at_build.size()) +
                                " list-build positions for " + std::to_string(n) + " particles");
  time_ = s.time;
  steps_ = s.steps;
  list_builds_ = s.list_builds;
  x_at_build_ = s.x_at_build;
  y_at_build_ = s.y_at_build;
  fracture_dissipated_ = s.fracture_dissipated;
  tool_work_ = s.tool_work;
  external_work_ = s.external_work;
  tool_friction_dissipated_ = s.tool_friction_dissipated;
  tool_damping_dissipated_ = s.tool_damping_dissipated;
  active_particle_steps_ = s.active_particle_steps;
  softening_dissipated_ = s.softening_dissipated;
  if (w_.particles.asleep.size() != n)
    throw std::invalid_argument("sleep flags for " + std::to_string(w_.particles.asleep.size()) +
                                " of " + std::to_string(n) + " particles");
  buildActiveSets(w_, active_);
  rebuildContactIndex();  // the pairs' bonds as restored
  // The sleeping discs have not moved since they fell asleep: the same value the last pass or
  // list build left.
  sleeping_max_disp_sq_ = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (w_.particles.asleep[i]) {
      const double dx = w_.particles.x[i] - x_at_build_[i], dy = w_.particles.y[i] - y_at_build_[i];
      sleeping_max_disp_sq_ = std::max(sleeping_max_disp_sq_, dx * dx + dy * dy);
    }
  max_displacement_sq_ = 0;  // recomputed by the next drift before it is used
  max_overlap_fraction_seen_ = 0;  // recomputed by the next contact phase
  last_broken_.clear();
  w_.pairs.resizeOutputs();
}

// Every thread's lists, not only the coming team's: a step with fewer threads than the last
// (a team only from kParallelMinParticles awake discs) must not read the last step's entries.
void Simulation::clearThreadLists() {
  for (auto& events : broken_by_thread_) events.clear();
  for (auto& shared : shared_by_thread_) shared.clear();
  for (auto& softened : softened_by_thread_) softened.clear();
}

void Simulation::sizeThreadScratch() {
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (broken_by_thread_.size() < threads) broken_by_thread_.resize(threads);
  if (shared_by_thread_.size() < threads) shared_by_thread_.resize(threads);
  if (softened_by_thread_.size() < threads) softened_by_thread_.resize(threads);
  if (disp_by_thread_.size() < threads) disp_by_thread_.resize(threads);
  if (bad_by_thread_.size() < threads) bad_by_thread_.resize(threads);
  if (worst_by_thread_.size() < threads) worst_by_thread_.resize(threads);
}

// One parallel region per step: the team forks once and meets at four barriers (after the
// drift, after the list update, after the bonds and the tool, after the contacts). Small
// systems run without a team (kParallelMinParticles).
void Simulation::step() {
  if (sleep_.enabled() && steps_ % sleep_.interval() == 0 &&
      sleep_.pass(w_, x_at_build_, y_at_build_, sleeping_max_disp_sq_))
    buildActiveSets(w_, active_);
  active_particle_steps_ += activeParticleCount();
  sizeThreadScratch();
  clearThreadLists();
  std::fill(worst_by_thread_.begin(), worst_by_thread_.end(), 0.0);
  std::exception_ptr failure;
  long first_bad = -1;
#pragma omp parallel if (activeParticleCount() >= kParallelMinParticles)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    driftChunk(t, threads);
#pragma omp barrier
#pragma omp single
    {
      try {
        first_bad = finishDrift(threads);
        if (first_bad < 0) {
          moveTool();
          updateNeighbourLists();
          addExternalWork();
          addExternalLoadsToSums();
        }
      } catch (...) {
        failure = std::current_exception();
      }
    }  // implicit barrier: every thread sees first_bad and failure
    if (first_bad < 0 && !failure) forcesInRegion(t, threads, true);
  }
  if (failure) std::rethrow_exception(failure);
  if (first_bad >= 0) {
    const ParticleArrays& p = w_.particles;
    std::ostringstream s;
    s << "position or rotation is not finite (x = " << p.x[first_bad] << " m, y = "
      << p.y[first_bad] << " m); the time step is probably above the stability limit";
    throw SimulationError(steps_, first_bad, s.str());
  }
  finishForces();
  checkInvariants();
  ++steps_;
}

void Simulation::computeForces(bool kick) {
  sizeThreadScratch();
  clearThreadLists();
  std::fill(worst_by_thread_.begin(), worst_by_thread_.end(), 0.0);
  resetForceSums();
#pragma omp parallel if (activeParticleCount() >= kParallelMinParticles)
  forcesInRegion(omp_get_thread_num(), omp_get_num_threads(), kick);
  finishForces();
}

// Called by every thread of the team. The tool (sequential, few discs) runs on thread 0 beside
// its share of the bonds; the contact phase needs the bonds' broken flags of this step.
void Simulation::forcesInRegion(int t, int threads, bool kick) {
  bondChunk(t, threads);
  if (t == 0) computeToolForces();
#pragma omp barrier
  bool broke = false;  // the same answer on every thread: the team takes the same branch
  for (int u = 0; u < threads; ++u) broke = broke || !broken_by_thread_[u].empty();
  if (broke) {
#pragma omp single
    rebuildContactIndex();  // a pair whose bond broke just now touches in this very step
  }
  contactChunk(t, threads);
#pragma omp barrier
  gatherAndKickChunk(t, threads, kick);
}

void Simulation::driftChunk(int t, int threads) {
  ParticleArrays& p = w_.particles;
  const double dt = params_.time_step, half = 0.5 * dt;
  long lo, hi;
  chunkOf(activeParticleCount(), t, threads, lo, hi);
  double max_disp_sq = 0;
  long first_bad = std::numeric_limits<long>::max();
  for (long a = lo; a < hi; ++a) {
    const long i = activeParticle(a);
    p.vx[i] += p.fx[i] * p.inv_mass[i] * half;
    p.vy[i] += p.fy[i] * p.inv_mass[i] * half;
    p.omega[i] += p.torque[i] * p.inv_inertia[i] * half;
    p.fx[i] = p.fy[i] = p.torque[i] = 0;  // this step's sums start here
    p.x[i] += p.vx[i] * dt;
    p.y[i] += p.vy[i] * dt;
    p.rotation[i] += p.omega[i] * dt;
    const double dx = p.x[i] - x_at_build_[i], dy = p.y[i] - y_at_build_[i];
    max_disp_sq = std::max(max_disp_sq, dx * dx + dy * dy);
    if (!std::isfinite(p.x[i] + p.y[i] + p.rotation[i])) first_bad = std::min(first_bad, i);
  }
  disp_by_thread_[t] = max_disp_sq;
  bad_by_thread_[t] = first_bad;
}

long Simulation::finishDrift(int threads) {
  double max_disp_sq = sleeping_max_disp_sq_;
  long first_bad = std::numeric_limits<long>::max();
  for (int t = 0; t < threads; ++t) {
    max_disp_sq = std::max(max_disp_sq, disp_by_thread_[t]);
    first_bad = std::min(first_bad, bad_by_thread_[t]);
  }
  time_ += params_.time_step;
  max_displacement_sq_ = max_disp_sq;
  return first_bad == std::numeric_limits<long>::max() ? -1 : first_bad;
}

void Simulation::moveTool() {
  if (w_.tool.shape) w_.tool.position += w_.tool.velocity * params_.time_step;
}

void Simulation::updateNeighbourLists() {
  const double half_skin = 0.5 * params_.skin;
  const bool particles_moved = max_displacement_sq_ > half_skin * half_skin;
  if (particles_moved) rebuildPairs();
  const bool tool_moved =
      (w_.tool.position - w_.tool.position_at_candidates).squaredNorm() > half_skin * half_skin;
  if (particles_moved || tool_moved) rebuildToolCandidates();
}

void Simulation::rebuildPairs() {
  const ParticleArrays& p = w_.particles;
  PairList& old = w_.pairs;
  // Peak memory: only the old list's pairs and springs are needed from here on (the rest is
  // rebuilt by rebuildContactIndex), and the finder's list goes once copied.
  old.touchable = {};
  old.offset = {};
  old.incidence = {};
  for (auto* v : {&old.force_x, &old.force_y, &old.torque_i, &old.torque_j, &old.damping_power,
                  &old.friction_work})
    *v = {};
  PairList next;
  {
    const auto found = findPairsLinkedCell(p.x, p.y, p.radius, params_.skin);
    next.i.resize(found.size());
    next.j.resize(found.size());
    for (std::size_t k = 0; k < found.size(); ++k) {
      next.i[k] = found[k].i;
      next.j[k] = found[k].j;
    }
  }
  next.bond.assign(next.size(), -1);
  next.spring.assign(next.size(), 0.0);
  std::size_t o = 0;
  for (std::size_t k = 0; k < next.size(); ++k) {
    const auto a = next.i[k], b = next.j[k];
    while (o < old.size() && (old.i[o] < a || (old.i[o] == a && old.j[o] < b))) ++o;
    if (o < old.size() && old.i[o] == a && old.j[o] == b) next.spring[k] = old.spring[o];
    for (std::int32_t e = w_.bond_offset[a]; e < w_.bond_offset[a + 1]; ++e) {
      const std::int32_t bond = w_.bond_incidence[e] >> 1;
      if (w_.bonds.i[bond] == b || w_.bonds.j[bond] == b) next.bond[k] = bond;
    }
  }
  w_.pairs = std::move(next);
  rebuildContactIndex();
  x_at_build_ = p.x;
  y_at_build_ = p.y;
  sleeping_max_disp_sq_ = 0;
  ++list_builds_;
}

// The pairs that can touch (no intact bond) and their gather index; after a list build and
// after a step that broke bonds. Bonded pairs never touch, so the contact phase and the gather
// skip them without looking.
void Simulation::rebuildContactIndex() {
  PairList& c = w_.pairs;
  const BondArrays& b = w_.bonds;
  const std::size_t n = w_.particles.size();
  c.touchable.clear();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bond[k] < 0 || b.broken[c.bond[k]]) c.touchable.push_back(static_cast<std::int32_t>(k));
  c.offset.assign(n + 1, 0);
  for (const std::int32_t k : c.touchable) {
    ++c.offset[c.i[k] + 1];
    ++c.offset[c.j[k] + 1];
  }
  for (std::size_t q = 0; q < n; ++q) c.offset[q + 1] += c.offset[q];
  c.incidence.resize(c.offset[n]);
  index_fill_.assign(c.offset.begin(), c.offset.end() - 1);
  for (std::size_t o = 0; o < c.touchable.size(); ++o) {
    const std::int32_t k = c.touchable[o];
    c.incidence[index_fill_[c.i[k]]++] = static_cast<std::int32_t>(2 * o);
    c.incidence[index_fill_[c.j[k]]++] = static_cast<std::int32_t>(2 * o + 1);
  }
  c.resizeOutputs();  // rewritten by every contact phase before the gather reads them
  buildActivePairs(w_, active_);
}

void Simulation::rebuildToolCandidates() {
  ToolState& tool = w_.tool;
  tool.candidates.clear();
  tool.position_at_candidates = tool.position;
  if (!tool.shape) return;
  const ParticleArrays& p = w_.particles;
  // Margin covers the skin (tool and particles each move < skin/2 before the next rebuild).
  const Vec2 lo = tool.position + tool.shape->boundsMin();
  const Vec2 hi = tool.position + tool.shape->boundsMax();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double reach = p.radius[i] + params_.skin;
    if (p.x[i] > lo.x() - reach && p.x[i] < hi.x() + reach && p.y[i] > lo.y() - reach &&
        p.y[i] < hi.y() + reach)
      tool.candidates.push_back(static_cast<std::int32_t>(i));
  }
  // Particles leaving the list lose their tool history only once out of contact (see tool phase).
}

// One loop per case [shared discs possible][some discs asleep][disc stress]: thread 0's bonds
// come first, so no earlier thread reaches its discs.
void Simulation::bondChunk(int t, int threads) {
  using Loop = void (Simulation::*)(int, int);
  static constexpr Loop kLoops[2][2][2] = {
      {{&Simulation::bondLoop<false, false, false>, &Simulation::bondLoop<false, false, true>},
       {&Simulation::bondLoop<false, true, false>, &Simulation::bondLoop<false, true, true>}},
      {{&Simulation::bondLoop<true, false, false>, &Simulation::bondLoop<true, false, true>},
       {&Simulation::bondLoop<true, true, false>, &Simulation::bondLoop<true, true, true>}}};
  (this->*kLoops[t > 0][!active_.all][disc_stress_])(t, threads);
}

template <bool kMayShare, bool kPartial, bool kStress>
void Simulation::bondLoop(int t, int threads) {
  ParticleArrays& p = w_.particles;
  BondArrays& b = w_.bonds;
  constexpr bool partial = kPartial;  // some discs sleep: the loop runs over the awake bonds
  const long m = partial ? static_cast<long>(active_.bonds.size()) : static_cast<long>(b.size());
  const double now = time_, dt = params_.time_step;
  long lo, hi;
  chunkOf(m, t, threads, lo, hi);
  // Per bond type, hoisted out of the loop (the same bits as deriving them per bond).
  std::array<BeamSectionConstants, kBondTypeCount> constants;
  std::array<double, kBondTypeCount> softening_length;
  for (int type = 0; type < kBondTypeCount; ++type) {
    constants[type] = BeamSectionConstants(b.sections[type]);
    softening_length[type] = effectiveSofteningLength(b.sections[type]);
  }
  auto& events = broken_by_thread_[t];
  auto& shared = shared_by_thread_[t];
  auto& softened = softened_by_thread_[t];
  // A disc's incidences are in bond order: it is shared when its first bond lies before this
  // chunk's first one (an earlier thread may add to its sums).
  const long first_bond = lo < hi ? (partial ? active_.bonds[lo] : lo) : 0;
  const auto addTerms = [&](std::int32_t q, double fx, double fy, double torque, double dissipated,
                            const FibreFrameStress& stress) {
    if (kMayShare && (w_.bond_incidence[w_.bond_offset[q]] >> 1) < first_bond) {
      shared.push_back({q, fx, fy, torque, dissipated, stress.transverse, stress.shear});
      return;
    }
    p.fx[q] += fx;
    p.fy[q] += fy;
    p.torque[q] += torque;
    p.damping_dissipated[q] += dissipated;
    if (kStress) {
      bond_stress_transverse_[q] += stress.transverse;
      bond_stress_shear_[q] += stress.shear;
    }
  };
  for (long a = lo; a < hi; ++a) {
    const long k = partial ? active_.bonds[a] : a;
    if (b.broken[k]) continue;
    const std::int32_t i = b.i[k], j = b.j[k];
    const BeamBondInput in{Vec2(p.x[j] - p.x[i], p.y[j] - p.y[i]),
                           Vec2(p.vx[j] - p.vx[i], p.vy[j] - p.vy[i]),
                           p.rotation[i],
                           p.rotation[j],
                           p.omega[i],
                           p.omega[j],
                           Vec2(b.rest_dir_x[k], b.rest_dir_y[k]),
                           b.rest_length[k]};
    const BeamSection& section = b.sections[b.type[k]];
    const BeamSectionConstants& c = constants[b.type[k]];
    const double kappa_f = ruptureIndex(softening_length[b.type[k]], b.rest_length[k]);
    const double kappa_before = b.peak_failure_index[k];
    const double damage_before = softeningDamage(kappa_before, kappa_f);
    const double tau = b.damping_time_by_type[b.type[k]];
    // Nearly every bond is undamaged: its forces without the energies, which only a bond
    // that breaks or starts to soften needs (it evaluates them below, rarely).
    const bool undamaged = damage_before == 0;
    BeamBondResult r = undamaged ? evaluateUndamagedBeamBond(in, c, tau)
                                 : evaluateBeamBond(in, c, tau, damage_before);
    const auto energies = [&]() -> const BeamBondResult& {
      if (undamaged) r = evaluateBeamBond(in, c, tau, damage_before);
      return r;
    };
    const FailureIndex f = section.failure_rule == FailureRule::BondStress
                               ? failureIndex(r, section)
                               : hashinFailureIndex(bondFibrePlaneStress(p, i, j), r, section);
    const FailureMode rupture = ruptureMode(f, kappa_f);
    if (rupture != FailureMode::Intact) {
      b.broken[k] = 1;
      b.peak_failure_index[k] = std::max(kappa_before, f.value);
      // The compression part stays as crack-face contact energy (see World::crack_contact).
      const double stretch = in.rel_position.norm() - in.rest_length;
      const double kept = stretch < 0 ? normalSpringEnergy(-stretch, w_.crack_contact[b.type[k]]) : 0.0;
      events.push_back({static_cast<std::int32_t>(k), energies().energy - kept, rupture});
      continue;
    }
    if (f.value > kappa_before && f.value > 1) {
      // Damage grows: the energy it takes out of the bond is dissipated by fracture.
      const double damage = softeningDamage(f.value, kappa_f);
      softened.push_back((damage - damage_before) * energies().damageable_energy);
      b.peak_failure_index[k] = f.value;
      r = evaluateBeamBond(in, c, tau, damage);
    } else if (f.value > kappa_before) {
      b.peak_failure_index[k] = f.value;
    }
    // The bond acts at its midpoint: from either end r (x) f = -(x_j - x_i)/2 (x) f_j.
    const FibreFrameStress stress =
        kStress ? fibrePlaneTerm(-0.5 * in.rel_position, r.force_on_j, w_.fibre_direction)
                : FibreFrameStress{0, 0};
    // Next to a sleeping disc the awake one books the whole of the bond's dissipation, and
    // the sleeping one's sums stay as they fell asleep.
    const bool i_asleep = partial && p.asleep[i], j_asleep = partial && p.asleep[j];
    if (!i_asleep)
      addTerms(i, -r.force_on_j.x(), -r.force_on_j.y(), r.torque_i,
               (j_asleep ? 1.0 : 0.5) * r.dissipation_power * dt, stress);
    if (!j_asleep)
      addTerms(j, r.force_on_j.x(), r.force_on_j.y(), r.torque_j,
               (i_asleep ? 1.0 : 0.5) * r.dissipation_power * dt, stress);
  }
}

void Simulation::resetForceSums() {
  ParticleArrays& p = w_.particles;
  for (long a = 0; a < activeParticleCount(); ++a) {
    const std::int32_t q = activeParticle(a);
    p.fx[q] = p.fy[q] = p.torque[q] = 0;
  }
  addExternalLoadsToSums();
}

// Before the bond phase: the gather began each disc's sum with its external load.
void Simulation::addExternalLoadsToSums() {
  ParticleArrays& p = w_.particles;
  for (const ParticleArrays::ExternalLoad& l : p.external_loads)
    if (!p.asleep[l.disc]) {
      p.fx[l.disc] = l.fx;
      p.fy[l.disc] = l.fy;
      p.torque[l.disc] = l.torque;
    }
}

// The shared discs' terms, in thread order and each thread's in bond order, for the discs of
// the gather chunk [lo, hi) (awake positions): after the bond phase's barrier.
void Simulation::addSharedBondTerms(long lo, long hi) {
  if (lo >= hi) return;
  ParticleArrays& p = w_.particles;
  const std::int32_t first = activeParticle(lo), last = activeParticle(hi - 1);
  for (const auto& shared : shared_by_thread_)
    for (const SharedBondTerm& s : shared)
      if (s.disc >= first && s.disc <= last) {
        p.fx[s.disc] += s.fx;
        p.fy[s.disc] += s.fy;
        p.torque[s.disc] += s.torque;
        p.damping_dissipated[s.disc] += s.dissipated;
        if (disc_stress_) {
          bond_stress_transverse_[s.disc] += s.stress_transverse;
          bond_stress_shear_[s.disc] += s.stress_shear;
        }
      }
}

// Sequential, after the force phases: broken bonds in bond order (released elastic energy goes
// to fracture, counts per particle), and the largest overlap of the step.
void Simulation::finishForces() {
  BondArrays& b = w_.bonds;
  const double now = time_;
  last_broken_.clear();
  for (const auto& softened : softened_by_thread_)
    for (const double e : softened) softening_dissipated_ += e;
  for (auto& events : broken_by_thread_)
    for (const BreakRecord& e : events) {
      b.addFailure(e.bond, e.mode, now);
      fracture_dissipated_ += e.released_energy;
      ++w_.particles.bonds_broken[b.i[e.bond]];
      ++w_.particles.bonds_broken[b.j[e.bond]];
      last_broken_.push_back({e.bond, now});
    }
  double worst = tool_worst_overlap_;
  for (const double v : worst_by_thread_) worst = std::max(worst, v);
  max_overlap_fraction_seen_ = worst;
}

void Simulation::contactChunk(int t, int threads) {
  const ParticleArrays& p = w_.particles;
  PairList& c = w_.pairs;
  const double dt = params_.time_step;
  const long n = static_cast<long>(active_.all ? c.touchable.size() : active_.pairs.size());
  long lo, hi;
  chunkOf(n, t, threads, lo, hi);
  double worst = 0;
  for (long a = lo; a < hi; ++a) {
    // o: position among the touchable pairs (the outputs' index); k: the pair (its spring).
    const long o = active_.all ? a : active_.pairs[a];
    const long k = c.touchable[o];
    c.force_x[o] = c.force_y[o] = c.torque_i[o] = c.torque_j[o] = 0;
    c.damping_power[o] = c.friction_work[o] = 0;
    const ContactParams& law = w_.contactLawFor(c.bond[k]);
    const std::int32_t i = c.i[k], j = c.j[k];
    const Vec2 d(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    const double reach = p.radius[i] + p.radius[j];
    const double dist_sq = d.squaredNorm();
    if (dist_sq >= reach * reach) {
      // Separation releases the tangential spring.
      if (c.spring[k] != 0) {
        c.friction_work[o] = 0.5 * law.tangential_stiffness * c.spring[k] * c.spring[k];
        c.spring[k] = 0;
      }
      continue;
    }
    const double dist = std::sqrt(dist_sq);
    const double overlap = reach - dist;
    worst = std::max(worst, overlap / std::min(p.radius[i], p.radius[j]));
    const Vec2 nrm = d / dist, tan = perp(nrm);
    // Contact point mid-overlap: lever arms sum to the centre distance, so the pair's torques
    // conserve angular momentum exactly.
    const double arm_i = p.radius[i] - 0.5 * overlap, arm_j = p.radius[j] - 0.5 * overlap;
    const Vec2 v_rel = Vec2(p.vx[j] - p.vx[i], p.vy[j] - p.vy[i]) -
                       (p.omega[j] * arm_j + p.omega[i] * arm_i) * tan;
    const NormalResult fn = Normal::evaluate(
        {overlap, -v_rel.dot(nrm), pairReducedMass(p.mass[i], p.mass[j])}, law);
    const TangentialResult ft = Tangential::evaluate(c.spring[k], {v_rel.dot(tan), fn.force, dt}, law);
    c.spring[k] = ft.spring;
    const Vec2 f = fn.force * nrm + ft.force * tan;
    c.force_x[o] = f.x();
    c.force_y[o] = f.y();
    c.torque_i[o] = -arm_i * ft.force;
    c.torque_j[o] = -arm_j * ft.force;
    c.damping_power[o] = fn.damping_power;
    c.friction_work[o] = ft.friction_work;
  }
  worst_by_thread_[t] = worst;
}

void Simulation::gatherAndKickChunk(int t, int threads, bool kick) {
  // Compiled twice: without sleeping discs the loop has no test for them.
  if (disc_stress_) {
    if (active_.all) gatherAndKickLoop<false, true>(t, threads, kick);
    else gatherAndKickLoop<true, true>(t, threads, kick);
  } else {
    if (active_.all) gatherAndKickLoop<false, false>(t, threads, kick);
    else gatherAndKickLoop<true, false>(t, threads, kick);
  }
}

template <bool partial, bool kStress>
void Simulation::gatherAndKickLoop(int t, int threads, bool kick) {
  ParticleArrays& p = w_.particles;
  const PairList& c = w_.pairs;
  const ToolState& tool = w_.tool;
  const double dt = params_.time_step, damping = params_.global_damping, half = 0.5 * dt;
  long lo, hi;
  chunkOf(activeParticleCount(), t, threads, lo, hi);
  // Next to a sleeping disc (`partial`) an awake one books the whole of a contact's dissipation
  // (the sleeping end books nothing).
  // The tool's candidates are ascending: walk them beside the chunk's discs.
  const std::vector<std::int32_t>& cand = tool.candidates;
  std::size_t next_cand =
      lo < hi ? std::lower_bound(cand.begin(), cand.end(), activeParticle(lo)) - cand.begin() : cand.size();
  addSharedBondTerms(lo, hi);
  for (long a = lo; a < hi; ++a) {
    const long q = activeParticle(a);
    // The external load and the bonds' terms are in the sums already (bond phase).
    double fx = p.fx[q], fy = p.fy[q], tq = p.torque[q];
    double dissipated = 0, friction = 0;
    // Only kStress: the disc stress (disc_stress.h) from the bonds' terms, the contacts' and
    // the tool's, read by the next step's bond phase. Sleeping discs keep theirs.
    FibreFrameStress stress{0, 0};
    if (kStress) {
      stress = {bond_stress_transverse_[q], bond_stress_shear_[q]};
      bond_stress_transverse_[q] = bond_stress_shear_[q] = 0;
    }
    for (std::int32_t e = c.offset[q]; e < c.offset[q + 1]; ++e) {
      const std::int32_t o = c.incidence[e] >> 1;  // position among the touchable pairs
      const bool is_j = c.incidence[e] & 1;
      fx += is_j ? c.force_x[o] : -c.force_x[o];
      fy += is_j ? c.force_y[o] : -c.force_y[o];
      tq += is_j ? c.torque_j[o] : c.torque_i[o];
      const double share =
          (partial && p.asleep[is_j ? c.i[c.touchable[o]] : c.j[c.touchable[o]]]) ? 1.0 : 0.5;
      dissipated += share * c.damping_power[o] * dt;
      friction += share * c.friction_work[o];
      if (kStress && (c.force_x[o] != 0 || c.force_y[o] != 0)) {
        // A contact acts mid-overlap, at arm_i along n from i and arm_j against n from j:
        // both ends give -arm n (x) f_j.
        const std::int32_t k = c.touchable[o], i = c.i[k], j = c.j[k];
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        const double dist = std::sqrt(dx * dx + dy * dy);
        const double overlap = p.radius[i] + p.radius[j] - dist;
        const double arm = (is_j ? p.radius[j] : p.radius[i]) - 0.5 * overlap;
        addFibrePlaneTerm(stress, Vec2(-arm * dx / dist, -arm * dy / dist),
                          Vec2(c.force_x[o], c.force_y[o]), w_.fibre_direction);
      }
    }
    if (damping > 0 && !p.clamped[q]) {
      const double inertia = 0.5 * p.mass[q] * p.radius[q] * p.radius[q];
      fx -= damping * p.mass[q] * p.vx[q];
      fy -= damping * p.mass[q] * p.vy[q];
      tq -= damping * inertia * p.omega[q];
      dissipated += damping * dt *
                    (p.mass[q] * (p.vx[q] * p.vx[q] + p.vy[q] * p.vy[q]) +
                     inertia * p.omega[q] * p.omega[q]);
    }
    while (next_cand < cand.size() && cand[next_cand] < q) ++next_cand;
    if (next_cand < cand.size() && cand[next_cand] == q) {
      if (tool.candidate_touching[next_cand]) {
        fx += tool.candidate_fx[next_cand];
        fy += tool.candidate_fy[next_cand];
        tq += tool.candidate_torque[next_cand];
        if (kStress)
          addFibrePlaneTerm(stress, Vec2(tool.candidate_lever_x[next_cand], tool.candidate_lever_y[next_cand]),
                            Vec2(tool.candidate_fx[next_cand], tool.candidate_fy[next_cand]),
                            w_.fibre_direction);
      }
      ++next_cand;
    }
    p.fx[q] = fx;
    p.fy[q] = fy;
    p.torque[q] = tq;
    p.damping_dissipated[q] += dissipated;
    p.friction_dissipated[q] += friction;
    if (kStress) {
      const double inv_volume = 1 / discCellVolume(p.radius[q], w_.thickness);
      p.fibre_plane_normal_stress[q] = stress.transverse * inv_volume;
      p.fibre_plane_shear_stress[q] = stress.shear * inv_volume;
    }
    if (kick) {
      p.vx[q] += fx * p.inv_mass[q] * half;
      p.vy[q] += fy * p.inv_mass[q] * half;
      p.omega[q] += tq * p.inv_inertia[q] * half;
    }
  }
}

// External loads do work at the half-step velocity (sequential: deterministic).
void Simulation::addExternalWork() {
  const ParticleArrays& p = w_.particles;
  const double dt = params_.time_step;
  for (const ParticleArrays::ExternalLoad& l : p.external_loads)
    if (l.fx != 0 || l.fy != 0 || l.torque != 0)
      external_work_ += dt * (l.fx * p.vx[l.disc] + l.fy * p.vy[l.disc] + l.torque * p.omega[l.disc]);
}

void Simulation::computeToolForces() {
  ToolState& tool = w_.tool;
  tool.force_on_tool = Vec2::Zero();
  tool_worst_overlap_ = 0;
  if (!tool.shape) return;
  const ParticleArrays& p = w_.particles;
  const double dt = params_.time_step;
  const ContactParams& law = tool.contact;
  double worst = 0;
  const std::size_t nc = tool.candidates.size();
  tool.candidate_fx.resize(nc);
  tool.candidate_fy.resize(nc);
  tool.candidate_torque.resize(nc);
  tool.candidate_touching.assign(nc, 0);
  if (disc_stress_) {
    tool.candidate_lever_x.resize(nc);
    tool.candidate_lever_y.resize(nc);
  }
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const std::int32_t i = tool.candidates[ci];
    const Vec2 local = Vec2(p.x[i], p.y[i]) - tool.position;
    const ToolProximity prox = tool.shape->proximity(local);
    const double overlap = p.radius[i] - prox.distance;
    if (overlap <= 0) {
      tool_friction_dissipated_ += 0.5 * law.tangential_stiffness * tool.spring[i] * tool.spring[i];
      tool.spring[i] = 0;
      continue;
    }
    worst = std::max(worst, overlap / p.radius[i]);
    const Vec2 nrm = prox.normal, tan = perp(nrm);
    const double arm = p.radius[i] - overlap;  // contact point on the tool's surface
    const Vec2 v_rel = Vec2(p.vx[i], p.vy[i]) - p.omega[i] * arm * tan - tool.velocity;
    const NormalResult fn = Normal::evaluate({overlap, -v_rel.dot(nrm), p.mass[i]}, law);
    const TangentialResult ft = Tangential::evaluate(tool.spring[i], {v_rel.dot(tan), fn.force, dt}, law);
    tool.spring[i] = ft.spring;
    const Vec2 f = fn.force * nrm + ft.force * tan;
    tool.candidate_touching[ci] = 1;  // added to the disc's force by the gather
    tool.candidate_fx[ci] = f.x();
    tool.candidate_fy[ci] = f.y();
    tool.candidate_torque[ci] = -arm * ft.force;
    if (disc_stress_) {
      tool.candidate_lever_x[ci] = -arm * nrm.x();
      tool.candidate_lever_y[ci] = -arm * nrm.y();
    }
    tool.force_on_tool -= f;
    tool_work_ += f.dot(tool.velocity) * dt;
    tool_damping_dissipated_ += fn.damping_power * dt;
    tool_friction_dissipated_ += ft.friction_work;
    if (prox.on_contour) tool.contour.add(prox.contour_s, fn.force, ft.force, ft.friction_work, dt);
  }
  tool_worst_overlap_ = worst;
}

void Simulation::checkInvariants() {
  if (max_overlap_fraction_seen_ <= params_.max_overlap_fraction) return;
  // Find the worst particle only now (rare): scan pairs and tool contacts in order.
  const ParticleArrays& p = w_.particles;
  long worst_particle = -1, worst_partner = -1;  // partner -2: the tool
  double worst = 0;
  for (std::size_t k = 0; k < w_.pairs.size(); ++k) {
    const auto i = w_.pairs.i[k], j = w_.pairs.j[k];
    if (w_.pairs.bond[k] >= 0 && !w_.bonds.broken[w_.pairs.bond[k]]) continue;
    const double ov = (p.radius[i] + p.radius[j] - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i])) /
                      std::min(p.radius[i], p.radius[j]);
    if (ov > worst) { worst = ov; worst_particle = i; worst_partner = j; }
  }
  if (w_.tool.shape)
    for (const auto i : w_.tool.candidates) {
      const double ov =
          (p.radius[i] - w_.tool.shape->proximity(Vec2(p.x[i], p.y[i]) - w_.tool.position).distance) /
          p.radius[i];
      if (ov > worst) { worst = ov; worst_particle = i; worst_partner = -2; }
    }
  std::ostringstream s;
  s << "overlap of " << max_overlap_fraction_seen_ << " radii with "
    << (worst_partner == -2 ? std::string("the tool") : "particle " + std::to_string(worst_partner))
    << " exceeds numerics.max_overlap_fraction = " << params_.max_overlap_fraction
    << " (contact too soft for the load, or time step too large)";
  throw SimulationError(steps_, worst_particle, s.str());
}

EnergySnapshot Simulation::energy() const {
  const ParticleArrays& p = w_.particles;
  EnergySnapshot e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.clamped[i]) {
      const double inertia = 0.5 * p.mass[i] * p.radius[i] * p.radius[i];
      e.kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                   0.5 * inertia * p.omega[i] * p.omega[i];
    }
    e.damping_dissipated += p.damping_dissipated[i];
    e.friction_dissipated += p.friction_dissipated[i];
  }
  const BondArrays& b = w_.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const auto bond = static_cast<std::int32_t>(k);
    e.bond += evaluateBeamBond(bondInput(w_, bond), b.sections[b.type[k]], 0, bondDamage(b, bond)).energy;
  }
  const PairList& c = w_.pairs;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.bond[k] >= 0 && !b.broken[c.bond[k]]) continue;
    const ContactParams& law = w_.contactLawFor(c.bond[k]);
    const auto i = c.i[k], j = c.j[k];
    const double overlap = p.radius[i] + p.radius[j] - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    if (overlap > 0) e.contact += normalSpringEnergy(overlap, law);
    e.contact += 0.5 * law.tangential_stiffness * c.spring[k] * c.spring[k];
  }
  if (w_.tool.shape) {
    const ContactParams& tl = w_.tool.contact;
    for (const auto i : w_.tool.candidates) {
      const double overlap =
          p.radius[i] - w_.tool.shape->proximity(Vec2(p.x[i], p.y[i]) - w_.tool.position).distance;
      if (overlap > 0) e.contact += normalSpringEnergy(overlap, tl);
      e.contact += 0.5 * tl.tangential_stiffness * w_.tool.spring[i] * w_.tool.spring[i];
    }
  }
  e.damping_dissipated += tool_damping_dissipated_;
  e.friction_dissipated += tool_friction_dissipated_;
  e.fracture_dissipated = softening_dissipated_ + fracture_dissipated_;
  e.tool_work = tool_work_;
  e.external_work = external_work_;
  return e;
}

}  // namespace chipdem
