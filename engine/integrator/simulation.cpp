#include "engine/integrator/simulation.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "engine/geometry/cell_list.h"
#include "engine/laws/beam_bond.h"
#include "engine/laws/bond_softening.h"
#include "engine/laws/hashin_failure.h"
#include "engine/integrator/diagnostics.h"
#include "engine/world/bond_state.h"
#include "engine/world/disc_stress.h"
#include "engine/team/parallel.h"

namespace chipdem {
namespace {

double pairReducedMass(double a, double b) { return a * b / (a + b); }

}  // namespace

double EnergySnapshot::balanceError(double initial_stored) const {
  const double work = tool_work + external_work;
  const double accounted = stored() + dissipated() + outflow + boundary_absorbed - initial_stored;
  const double scale = std::max(std::abs(work), std::abs(accounted));
  if (scale <= 0) return 0;
  return std::abs(accounted - work) / scale;
}

Simulation::Simulation(World& world, const SimulationParams& params)
    : w_(world), params_(params), contact_law_(world.contact_law) {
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
  computeForcesInPlace();  // at t = 0
}

// Forces at the current positions with a zero step: springs and energy accounts must not
// advance, no time passes.
void Simulation::computeForcesInPlace() {
  const double dt = params_.time_step;
  params_.time_step = 0;
  computeForces(false);
  params_.time_step = dt;
}

SimulationState Simulation::saveState() const { return state_; }

void Simulation::restoreState(const SimulationState& s) {
  const std::size_t n = w_.particles.size();
  if (s.x_at_build.size() != n || s.y_at_build.size() != n)
    throw std::invalid_argument("simulation state has " + std::to_string(s.x_at_build.size()) +
                                " list-build positions for " + std::to_string(n) + " particles");
  state_ = s;
  if (w_.particles.asleep.size() != n)
    throw std::invalid_argument("sleep flags for " + std::to_string(w_.particles.asleep.size()) +
                                " of " + std::to_string(n) + " particles");
  buildActiveSets(w_, active_);
  w_.pairs.dashpot.resize(w_.pairs.size());  // derived, not stored
  for (std::size_t k = 0; k < w_.pairs.size(); ++k)
    w_.pairs.dashpot[k] = pairDashpot(w_.pairs.i[k], w_.pairs.j[k], w_.pairs.bond[k]);
  rebuildGatherIndex();
  // The sleeping discs have not moved since they fell asleep: the same value the last pass or
  // list build left.
  sleeping_max_disp_sq_ = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (w_.particles.asleep[i]) {
      const double dx = w_.particles.x[i] - state_.x_at_build[i], dy = w_.particles.y[i] - state_.y_at_build[i];
      sleeping_max_disp_sq_ = std::max(sleeping_max_disp_sq_, dx * dx + dy * dy);
    }
  overlap_excess_ = 0;  // recomputed by the next contact phase
  last_broken_.clear();
  w_.pairs.resizeOutputs(disc_stress_);
}

// Every thread's lists, not only the coming team's: a step with fewer threads than the last
// (a team only from kParallelMinParticles awake discs) must not read the last step's entries.
void Simulation::clearThreadLists() {
  for (ThreadScratch& s : thread_) {
    s.broken.clear();
    s.softened.clear();
    s.shared_bonds.clear();
    s.shared_contacts.clear();
    s.bond_terms_reach = s.contact_terms_reach = DiscSpan{};
    s.excess = 0;
  }
  joined_terms_.clear();
}

void Simulation::sizeThreadScratch() {
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (thread_.size() < threads) thread_.resize(threads);
  phase_clock_.size(static_cast<int>(threads));
}

void Simulation::enablePhaseTimes(bool on) {
  phase_clock_.enable(on);
  sizeThreadScratch();
}

// One parallel region per step (advance: one for many): the team meets at two barriers, after
// the drift and after the forces (bonds, contacts, tool), plus one after a list update and one
// after a step that broke bonds. Every thread reads the same shared values at the same point to
// decide whether there is a list update (or a broken bond, or a non-finite disc), so the whole
// team takes the same branch. Small systems run without a team (kParallelMinParticles).
void Simulation::step() {
  StepShared shared;
  phase_clock_.start(0);  // slot 0 exists once enabled; beginStep sizes the others
  beginStep(shared);
  phase_clock_.mark(0, TeamPhase::BetweenSteps);
  if (wantsTeam()) {
#pragma omp parallel
    {
      const int t = omp_get_thread_num();
      if (t != 0) phase_clock_.start(t);  // (the others' wait at the join is not timed)
      stepInTeam(t, omp_get_num_threads(), shared);
    }
    phase_clock_.mark(0, TeamPhase::EndBarrier);
  } else {
    stepInTeam(0, 1, shared);  // no region: even a team of one costs libgomp's futex calls
  }
  endStep(shared);
  phase_clock_.mark(0, TeamPhase::BetweenSteps);
}

bool Simulation::wantsTeam() const {
  return omp_get_max_threads() > 1 && activeParticleCount() >= kParallelMinParticles;
}

// One team for all the steps: no fork and join per step (3.2 us on two threads here,
// bench_team). Thread 0 runs the serial parts between the steps and after_step while the
// others wait at the barrier; all read `stop` after it, so the whole team leaves together.
void Simulation::advance(long steps, const std::function<bool()>& after_step) {
  if (steps <= 0) return;
  if (!wantsTeam()) {
    for (long k = 0; k < steps; ++k) {
      step();
      if (!after_step()) return;
    }
    return;
  }
  sizeThreadScratch();  // for the whole team, before it starts (beginStep runs inside it)
  StepShared shared;
  std::exception_ptr failure;
  bool stop = false;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    const auto onThreadZero = [&](auto&& fn) {
      if (t != 0) return;
      try {
        fn();
      } catch (...) {
        failure = std::current_exception();
        stop = true;
      }
    };
    onThreadZero([&] { beginStep(shared); });
    team_barrier_.wait(threads);
    phase_clock_.start(t);
    for (long k = 0; !stop; ++k) {
      stepInTeam(t, threads, shared);
      team_barrier_.wait(threads);
      phase_clock_.mark(t, TeamPhase::EndBarrier);
      onThreadZero([&] {
        endStep(shared);
        stop = !after_step() || k + 1 >= steps;
        if (!stop) beginStep(shared);
      });
      team_barrier_.wait(threads);
      phase_clock_.mark(t, TeamPhase::BetweenSteps);
    }
  }
  if (failure) std::rethrow_exception(failure);
}

// Before the team: the sleep pass, the thread scratch, the clock and the tool.
void Simulation::beginStep(StepShared& shared) {
  if (sleep_.enabled() && state_.steps % sleep_.interval() == 0 &&
      sleep_.pass(w_, state_.x_at_build, state_.y_at_build, sleeping_max_disp_sq_))
    buildActiveSets(w_, active_);
  state_.active_particle_steps += activeParticleCount();
  sizeThreadScratch();
  clearThreadLists();
  sizeToolTerms();  // a restored state brings its own candidates
  shared = StepShared{};
  // What the list-update decision reads besides the drift's maxima, as it was before the step:
  // the update itself changes both, and a thread may still be deciding when another has begun it.
  shared.sleeping_disp_sq = sleeping_max_disp_sq_;
  shared.tool_at_candidates = w_.tool.position_at_candidates;
  shared.tool_before = w_.tool.position;
  state_.time += params_.time_step;
  moveTool();
}

// The step's parallel part, on every thread of the team.
void Simulation::stepInTeam(int t, int threads, StepShared& shared) {
  if (t == 0) shared.team = threads;
  driftChunk(t, threads);
  phase_clock_.mark(t, TeamPhase::Drift);
  team_barrier_.wait(threads);
  phase_clock_.mark(t, TeamPhase::DriftBarrier);
  const long bad = firstBadDisc(threads);
  if (bad >= 0) {
    if (t == 0) {
      shared.first_bad = bad;
      w_.tool.position = shared.tool_before;  // as it was: the step stops before the tool moves
    }
    return;
  }
  const double disp_sq = maxDisplacementSq(threads, shared.sleeping_disp_sq);
  const ListUpdate update = listUpdateNeeded(disp_sq, shared.tool_at_candidates);
  if (update.pairs || update.tool) rebuildListsInTeam(t, threads, update, shared);
  if (t == 0) addExternalWork();  // reads velocities, which the gather changes after a barrier
  phase_clock_.mark(t, TeamPhase::ListUpdate);
  if (!shared.failure) forcesInRegion(t, threads, true);
}

// After the team: its failures, the balancer, the broken bonds and the invariants.
void Simulation::endStep(const StepShared& shared) {
  if (shared.failure) std::rethrow_exception(shared.failure);
  const long first_bad = shared.first_bad;
  if (first_bad >= 0) {
    const ParticleArrays& p = w_.particles;
    std::ostringstream s;
    s << "position or rotation is not finite (x = " << p.x[first_bad] << " m, y = "
      << p.y[first_bad] << " m); the time step is probably above the stability limit";
    throw SimulationError(state_.steps, first_bad, s.str());
  }
  updateBalancer(shared.team);
  finishForces();
  checkInvariants();
  ++state_.steps;
  phase_clock_.countStep();
}

void Simulation::computeForces(bool kick) {
  sizeThreadScratch();
  clearThreadLists();
  sizeToolTerms();
  resetForceSums();
  if (wantsTeam()) {
#pragma omp parallel
    forcesInRegion(omp_get_thread_num(), omp_get_num_threads(), kick);
  } else {
    forcesInRegion(0, 1, kick);
  }
  finishForces();
}

// Called by every thread of the team: its share of the bonds, the contacts and the tool's
// candidates (each on the thread whose discs they touch). No listed pair has an intact bond,
// so the contacts do not wait for the bonds; the pairs of bonds broken in this step join the
// list after them.
void Simulation::forcesInRegion(int t, int threads, bool kick) {
  const double start = threads > 1 ? omp_get_wtime() : 0.0;
  // Timed in a step only (computeForces's calls, between steps, do not kick).
  const auto mark = [&](TeamPhase phase) {
    if (kick) phase_clock_.mark(t, phase);
  };
  bondChunk(t, threads);
  mark(TeamPhase::Bonds);
  contactChunk(t, threads);
  mark(TeamPhase::Contacts);
  toolChunk(t, threads);
  mark(TeamPhase::Tool);
  ThreadScratch& own = thread_[t];
  own.bond_terms_reach = discSpanOf(own.shared_bonds);
  own.contact_terms_reach = discSpanOf(own.shared_contacts);
  // The discs no other thread adds terms to are complete already: gather them before the
  // barrier, while the other threads finish their forces.
  long lo, hi;
  discChunkOf(t, threads, lo, hi);
  const long early = earlyGatherStart(t, threads, lo, hi);
  gatherAndKickRange(early, hi, kick, false);  // they have no waiting terms (early_gather.cpp)
  const double forces_end = threads > 1 ? omp_get_wtime() : 0.0;
  mark(TeamPhase::EarlyGather);
  team_barrier_.wait(threads);
  mark(TeamPhase::ForceBarrier);
  bool broke = false;  // the same answer on every thread: the team takes the same branch
  for (int u = 0; u < threads; ++u) broke = broke || !thread_[u].broken.empty();
  if (broke) {
    if (t == 0) addBrokenBondPairs();  // a pair whose bond broke just now touches in this very step
    team_barrier_.wait(threads);
  }
  if (t == toolSummingThread(threads)) sumToolTerms();
  mark(TeamPhase::BrokenAndTool);
  gatherAndKickRange(lo, early, kick, true);
  mark(TeamPhase::LateGather);
  // What the balancer evens out: the work between the drift barrier and the force barrier.
  // Balanced on the whole step instead, the chip's thread (its drift and its boundary discs'
  // gather are longer) got fewer bonds and waited at the force barrier: 2 % slower (in turn).
  if (threads > 1) thread_[t].work_seconds = forces_end - start;
}

namespace {

// The drift's arrays: local pointers, so that the loop over all discs vectorises.
struct DriftArrays {
  double *vx, *vy, *omega, *fx, *fy, *torque, *x, *y, *rotation;
  const double *inv_mass, *inv_inertia, *x_at_build, *y_at_build;
};

// Disc i's first half kick and drift; its displacement since the list build into
// max_disp_sq, and 0 into `finite` when its position and rotation are finite (else NaN).
inline void driftDisc(const DriftArrays& d, long i, double dt, double half, double& max_disp_sq,
                      double& finite) {
  d.vx[i] += d.fx[i] * d.inv_mass[i] * half;
  d.vy[i] += d.fy[i] * d.inv_mass[i] * half;
  d.omega[i] += d.torque[i] * d.inv_inertia[i] * half;
  d.fx[i] = d.fy[i] = d.torque[i] = 0;  // this step's sums start here
  d.x[i] += d.vx[i] * dt;
  d.y[i] += d.vy[i] * dt;
  d.rotation[i] += d.omega[i] * dt;
  const double dx = d.x[i] - d.x_at_build[i], dy = d.y[i] - d.y_at_build[i];
  const double disp_sq = dx * dx + dy * dy;
  max_disp_sq = disp_sq > max_disp_sq ? disp_sq : max_disp_sq;
  finite += (d.x[i] + d.y[i] + d.rotation[i]) * 0;  // inf * 0 and NaN * 0 are NaN
}

}  // namespace

// The first disc of thread t's share of the team's work: the first disc of its bond chunk (its
// chunk of discs, without bonds), never before the previous thread's. Its drift and gather
// (discChunkOf), contacts (contactChunkStart) and tool candidates (toolChunk) start there, so a
// thread works on the discs its bonds reach and their cache lines stay on its core.
std::int32_t Simulation::firstDiscOf(int t, int threads) const {
  const long m = static_cast<long>(active_.all ? w_.bonds.size() : active_.bonds.size());
  const long discs = activeParticleCount();
  std::int32_t first = 0;
  for (int u = 1; u <= t; ++u) {
    const long items = m > 0 ? m : discs;
    long lo, hi;
    balancer_.chunkOf(items, u, threads, lo, hi);
    if (lo >= items) return std::numeric_limits<std::int32_t>::max();  // after every disc
    first = std::max(first, m > 0 ? w_.bonds.i[active_.all ? lo : active_.bonds[lo]] : activeParticle(lo));
  }
  return first;
}

// [lo, hi) of the awake discs' positions for thread t's drift and gather (see firstDiscOf). A
// split of their own, balanced on their own times, measured no faster on the default cut: the
// discs between the two splits' bounds then cross between the cores twice a step.
void Simulation::discChunkOf(int t, int threads, long& lo, long& hi) const {
  const long n = activeParticleCount();
  const auto discAt = [this](long a) { return activeParticle(a); };
  lo = firstPositionOf(t, threads, n, discAt);
  hi = firstPositionOf(t + 1, threads, n, discAt);
}

// After a step of a team: the split moves toward equal times of the threads' forces and early gather.
void Simulation::updateBalancer(int team) {
  if (team < 2) return;
  seconds_by_thread_.resize(team);
  for (int t = 0; t < team; ++t) seconds_by_thread_[t] = thread_[t].work_seconds;
  balancer_.update(team, seconds_by_thread_);
}

void Simulation::driftChunk(int t, int threads) {
  ParticleArrays& p = w_.particles;
  const double dt = params_.time_step, half = 0.5 * dt;
  long lo, hi;
  discChunkOf(t, threads, lo, hi);
  const DriftArrays d{p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
                      p.torque.data(), p.x.data(), p.y.data(), p.rotation.data(),
                      p.inv_mass.data(), p.inv_inertia.data(), state_.x_at_build.data(), state_.y_at_build.data()};
  double max_disp_sq = 0, finite = 0;
  if (active_.all) {
#pragma omp simd reduction(max : max_disp_sq) reduction(+ : finite)
    for (long i = lo; i < hi; ++i) driftDisc(d, i, dt, half, max_disp_sq, finite);
  } else {
    for (long a = lo; a < hi; ++a) driftDisc(d, active_.particles[a], dt, half, max_disp_sq, finite);
  }
  long first_bad = std::numeric_limits<long>::max();
  if (finite != 0)  // rare: the step stops; find the first such disc
    for (long a = lo; a < hi && first_bad == std::numeric_limits<long>::max(); ++a) {
      const long i = activeParticle(a);
      if (!std::isfinite(p.x[i] + p.y[i] + p.rotation[i])) first_bad = i;
    }
  thread_[t].disp_sq = max_disp_sq;
  thread_[t].first_bad = first_bad;
  addExternalLoadsToChunk(lo, hi);
  addBoundaryForcesToChunk(lo, hi, true);
}

long Simulation::firstBadDisc(int threads) const {
  long first_bad = std::numeric_limits<long>::max();
  for (int t = 0; t < threads; ++t) first_bad = std::min(first_bad, thread_[t].first_bad);
  return first_bad == std::numeric_limits<long>::max() ? -1 : first_bad;
}

double Simulation::maxDisplacementSq(int threads, double sleeping_disp_sq) const {
  double max_disp_sq = sleeping_disp_sq;
  for (int t = 0; t < threads; ++t) max_disp_sq = std::max(max_disp_sq, thread_[t].disp_sq);
  return max_disp_sq;
}

void Simulation::moveTool() {
  if (w_.tool.shape) w_.tool.position += w_.tool.velocity * params_.time_step;
}

// A disc or the tool has moved half the skin since the last build (after the drift).
Simulation::ListUpdate Simulation::listUpdateNeeded(double max_disp_sq, const Vec2& tool_at_candidates) const {
  const double half_skin = 0.5 * params_.skin;
  const bool particles_moved = max_disp_sq > half_skin * half_skin;
  const bool tool_moved =
      (w_.tool.position - tool_at_candidates).squaredNorm() > half_skin * half_skin;
  return {particles_moved, particles_moved || tool_moved};
}

double Simulation::pairDashpot(std::int32_t a, std::int32_t b, std::int32_t bond) const {
  const double reduced_mass = pairReducedMass(w_.particles.mass[a], w_.particles.mass[b]);
  return withContactLaw(contact_law_, [&](auto law) {
    return decltype(law)::dashpot(bond >= 0, reduced_mass, w_.contactLawFor(bond));
  });
}

// The bond joining a and b that is still intact, or else the last broken one, or -1.
std::int32_t Simulation::bondBetween(std::int32_t a, std::int32_t b) const {
  std::int32_t found = -1;
  for (std::int32_t e = w_.bond_offset[a]; e < w_.bond_offset[a + 1]; ++e) {
    const std::int32_t bond = w_.bond_incidence[e] >> 1;
    if (w_.bonds.i[bond] != b && w_.bonds.j[bond] != b) continue;
    if (!w_.bonds.broken[bond]) return bond;
    found = bond;
  }
  return found;
}

// The pairs of the bonds broken in this step join the list where the last list build would
// have listed them (closer than the cut-off at the build positions), with no spring yet; in
// the same step, since a bond broken in compression hands its force on to the contact.
void Simulation::addBrokenBondPairs() {
  const BondArrays& b = w_.bonds;
  added_.clear();
  for (const ThreadScratch& s : thread_)
    for (const BreakRecord& e : s.broken) {
      const std::int32_t lo = std::min(b.i[e.bond], b.j[e.bond]), hi = std::max(b.i[e.bond], b.j[e.bond]);
      const std::int32_t bond = bondBetween(lo, hi);  // another bond may still join them
      if (b.broken[bond] && withinCutoff(state_.x_at_build, state_.y_at_build, w_.particles.radius, lo, hi, params_.skin))
        added_.push_back({lo, hi});
    }
  if (added_.empty()) return;
  std::sort(added_.begin(), added_.end(),
            [](const CandidatePair& u, const CandidatePair& v) { return u.i < v.i || (u.i == v.i && u.j < v.j); });
  added_.erase(std::unique(added_.begin(), added_.end(),
                           [](const CandidatePair& u, const CandidatePair& v) { return u.i == v.i && u.j == v.j; }),
               added_.end());
  PairList& c = w_.pairs;
  const std::size_t n_old = c.size(), n_new = n_old + added_.size();
  std::vector<double>* outputs[] = {&c.force_x, &c.force_y};  // empty without the disc stress
  for (auto* v : {&c.i, &c.j, &c.bond}) v->resize(n_new);
  c.spring.resize(n_new);
  c.dashpot.resize(n_new);
  if (disc_stress_)
    for (auto* v : outputs) v->resize(n_new);
  // Merge from the back, in place; this step's outputs move with their pairs.
  std::size_t from = n_old, add = added_.size(), to = n_new;
  double excess = 0;
  while (add > 0) {
    const CandidatePair& q = added_[add - 1];
    --to;
    if (from > 0 && (c.i[from - 1] > q.i || (c.i[from - 1] == q.i && c.j[from - 1] > q.j))) {
      --from;
      c.i[to] = c.i[from];
      c.j[to] = c.j[from];
      c.bond[to] = c.bond[from];
      c.spring[to] = c.spring[from];
      c.dashpot[to] = c.dashpot[from];
      if (disc_stress_)
        for (auto* v : outputs) (*v)[to] = (*v)[from];
    } else {
      --add;
      c.i[to] = q.i;
      c.j[to] = q.j;
      c.bond[to] = bondBetween(q.i, q.j);
      c.spring[to] = 0;
      c.dashpot[to] = pairDashpot(q.i, q.j, c.bond[to]);
      excess = std::max(excess, pairContact(to));
    }
  }
  thread_[0].excess = std::max(thread_[0].excess, excess);  // a maximum: any order
  rebuildGatherIndex();
}

// Each disc's pairs (the contact phase reads a disc's first pair, discStress all of them);
// after a list build and after a step that broke bonds.
void Simulation::rebuildGatherIndex() {
  PairList& c = w_.pairs;
  const std::size_t n = w_.particles.size();
  c.offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    ++c.offset[c.i[k] + 1];
    ++c.offset[c.j[k] + 1];
  }
  for (std::size_t q = 0; q < n; ++q) c.offset[q + 1] += c.offset[q];
  c.incidence.resize(c.offset[n]);
  index_fill_.assign(c.offset.begin(), c.offset.end() - 1);
  for (std::size_t k = 0; k < c.size(); ++k) {
    c.incidence[index_fill_[c.i[k]]++] = static_cast<std::int32_t>(2 * k);
    c.incidence[index_fill_[c.j[k]]++] = static_cast<std::int32_t>(2 * k + 1);
  }
  c.has_cracks = std::any_of(c.bond.begin(), c.bond.end(), [](std::int32_t b) { return b >= 0; });
  buildActivePairs(w_, active_);
  rebuildReaches();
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
    if (p.asleep[i] == kLeftDomain) continue;
    const double reach = p.radius[i] + params_.skin;
    if (p.x[i] > lo.x() - reach && p.x[i] < hi.x() + reach && p.y[i] > lo.y() - reach &&
        p.y[i] < hi.y() + reach)
      tool.candidates.push_back(static_cast<std::int32_t>(i));
  }
  // Particles leaving the list lose their tool history only once out of contact (see tool phase).
  sizeToolTerms();
}

void Simulation::resetForceSums() {
  ParticleArrays& p = w_.particles;
  for (long a = 0; a < activeParticleCount(); ++a) {
    const std::int32_t q = activeParticle(a);
    p.fx[q] = p.fy[q] = p.torque[q] = 0;
  }
  addExternalLoadsToChunk(0, activeParticleCount());
  addBoundaryForcesToChunk(0, activeParticleCount(), false);
}

// The drift starts this step's sums of its chunk's discs with their external loads (before the
// barrier that precedes the bond phase); loads are few and ascending by disc.
void Simulation::addExternalLoadsToChunk(long lo, long hi) {
  const auto& loads = w_.particles.external_loads;
  if (lo >= hi || loads.empty()) return;
  ParticleArrays& p = w_.particles;
  const std::int32_t first = activeParticle(lo), last = activeParticle(hi - 1);
  auto l = std::lower_bound(loads.begin(), loads.end(), first,
                            [](const ParticleArrays::ExternalLoad& x, std::int32_t i) { return x.disc < i; });
  for (; l != loads.end() && l->disc <= last; ++l)
    if (!p.asleep[l->disc]) {
      p.fx[l->disc] = l->fx;
      p.fy[l->disc] = l->fy;
      p.torque[l->disc] = l->torque;
    }
}

void Simulation::addBoundaryForcesToChunk(long lo, long hi, bool book) {
  BoundaryAnchors& a = w_.boundary;
  if (lo >= hi || a.empty()) return;
  ParticleArrays& p = w_.particles;
  const double dt = params_.time_step;
  const std::int32_t first = activeParticle(lo), last = activeParticle(hi - 1);
  for (std::size_t k = std::lower_bound(a.disc.begin(), a.disc.end(), first) - a.disc.begin();
       k < a.size() && a.disc[k] <= last; ++k) {
    const std::int32_t i = a.disc[k];
    if (p.asleep[i]) continue;
    const Sym2 &z = a.dashpot[k], &c = a.spring[k];
    const double vx = p.vx[i], vy = p.vy[i];
    const double ux = p.x[i] - a.rest_x[k], uy = p.y[i] - a.rest_y[k];
    const double zvx = z.xx * vx + z.xy * vy, zvy = z.xy * vx + z.yy * vy;
    p.fx[i] -= zvx + c.xx * ux + c.xy * uy;
    p.fy[i] -= zvy + c.xy * ux + c.yy * uy;
    if (book) a.absorbed[k] += dt * (zvx * vx + zvy * vy);
  }
}

// The terms that waited for the gather, for the discs of its chunk [lo, hi) (awake positions),
// after the force barrier: the bonds' shared terms (in thread order, each thread's in bond
// order), then the contacts' (in thread order, each in pair order), then the joined pairs'.
void Simulation::addDeferredTerms(long lo, long hi) {
  if (lo >= hi) return;
  const std::int32_t first = activeParticle(lo), last = activeParticle(hi - 1);
  for (const ThreadScratch& s : thread_)
    if (s.bond_terms_reach.meets(first, last)) addDeferred(s.shared_bonds, first, last);
  for (const ThreadScratch& s : thread_)
    if (s.contact_terms_reach.meets(first, last)) addDeferred(s.shared_contacts, first, last);
  addDeferred(joined_terms_, first, last);
}

template <class Term>
Simulation::DiscSpan Simulation::discSpanOf(const std::vector<Term>& terms) {
  DiscSpan span;
  if (terms.empty()) return span;
  span.first = span.last = terms.front().disc;
  for (const Term& s : terms) {
    span.first = std::min(span.first, s.disc);
    span.last = std::max(span.last, s.disc);
  }
  return span;
}

template <class Term>
void Simulation::addDeferred(const std::vector<Term>& terms, std::int32_t first, std::int32_t last) {
  ParticleArrays& p = w_.particles;
  for (const Term& s : terms)
    if (s.disc >= first && s.disc <= last) {
      p.fx[s.disc] += s.fx;
      p.fy[s.disc] += s.fy;
      p.torque[s.disc] += s.torque;
      p.damping_dissipated[s.disc] += s.dissipated;
      if constexpr (std::is_same_v<Term, SharedContactTerm>) p.friction_dissipated[s.disc] += s.friction;
      if (disc_stress_) {
        bond_stress_transverse_[s.disc] += s.stress_transverse;
        bond_stress_shear_[s.disc] += s.stress_shear;
      }
    }
}

// Sequential, after the force phases (the tool's sums are in: forcesInRegion): broken bonds in bond order (released elastic energy goes
// to fracture, counts per particle), and the largest overlap of the step.
void Simulation::finishForces() {
  BondArrays& b = w_.bonds;
  const double now = state_.time;
  last_broken_.clear();
  for (const ThreadScratch& s : thread_)
    for (const FractureAccount& e : s.softened) state_.fracture.add(e);
  for (const ThreadScratch& s : thread_)
    for (const BreakRecord& e : s.broken) {
      const Vec2 from_tool = fromToolEdge(e.bond);
      b.addFailure(e.bond, e.mode, now, {e.axial_stress, e.bending_stress, e.damage, from_tool.x(), from_tool.y()});
      state_.fracture.released += e.released_energy;
      ++w_.particles.bonds_broken[b.i[e.bond]];
      ++w_.particles.bonds_broken[b.j[e.bond]];
      last_broken_.push_back({e.bond, now});
    }
  double excess = tool_overlap_excess_;
  for (const ThreadScratch& s : thread_) excess = std::max(excess, s.excess);
  overlap_excess_ = excess;
}

// The gather and second half kick of the awake discs at positions [lo, hi), with the terms that
// waited in the threads' lists when `waiting_terms` (after the force barrier only: before it,
// the other threads are still writing theirs).
void Simulation::gatherAndKickRange(long lo, long hi, bool kick, bool waiting_terms) {
  if (lo >= hi) return;
  if (waiting_terms) addDeferredTerms(lo, hi);
  // Compiled twice: without sleeping discs the loop has no test for them.
  if (disc_stress_) {
    if (active_.all) gatherAndKickLoop<false, true>(lo, hi, kick);
    else gatherAndKickLoop<true, true>(lo, hi, kick);
  } else {
    if (active_.all) gatherAndKickLoop<false, false>(lo, hi, kick);
    else gatherAndKickLoop<true, false>(lo, hi, kick);
  }
}

template <bool partial, bool kStress>
void Simulation::gatherAndKickLoop(long lo, long hi, bool kick) {
  ParticleArrays& p = w_.particles;
  const ToolState& tool = w_.tool;
  const double dt = params_.time_step, damping = params_.global_damping, half = 0.5 * dt;
  // The tool's candidates are ascending: walk them beside the chunk's discs.
  const std::vector<std::int32_t>& cand = tool.candidates;
  std::size_t next_cand =
      lo < hi ? std::lower_bound(cand.begin(), cand.end(), activeParticle(lo)) - cand.begin() : cand.size();
  if (!kStress && damping <= 0) {
    // The sums are complete but for the tool's force on its few discs: add it, then kick.
    for (; next_cand < cand.size() && cand[next_cand] <= activeParticle(hi - 1); ++next_cand) {
      const std::int32_t q = cand[next_cand];
      if (!tool.candidate_touching[next_cand] || (partial && p.asleep[q])) continue;
      p.fx[q] += tool.candidate_fx[next_cand];
      p.fy[q] += tool.candidate_fy[next_cand];
      p.torque[q] += tool.candidate_torque[next_cand];
    }
    if (kick) kickChunk(lo, hi);
    return;
  }
  for (long a = lo; a < hi; ++a) {
    const long q = activeParticle(a);
    // The external load, the bonds' and the contacts' terms are in the sums already.
    double fx = p.fx[q], fy = p.fy[q], tq = p.torque[q];
    // Only kStress: the disc stress (disc_stress.h) from the bonds' and contacts' terms and
    // the tool's, read by the next step's bond phase. Sleeping discs keep theirs.
    FibreFrameStress stress{0, 0};
    if (kStress) {
      stress = {bond_stress_transverse_[q], bond_stress_shear_[q]};
      bond_stress_transverse_[q] = bond_stress_shear_[q] = 0;
    }
    if (damping > 0 && !p.clamped[q]) {
      const double inertia = 0.5 * p.mass[q] * p.radius[q] * p.radius[q];
      fx -= damping * p.mass[q] * p.vx[q];
      fy -= damping * p.mass[q] * p.vy[q];
      tq -= damping * inertia * p.omega[q];
      p.damping_dissipated[q] += damping * dt *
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

// The second half kick of the chunk's discs [lo, hi) (awake positions).
void Simulation::kickChunk(long lo, long hi) {
  ParticleArrays& p = w_.particles;
  const double half = 0.5 * params_.time_step;
  double *vx = p.vx.data(), *vy = p.vy.data(), *omega = p.omega.data();
  const double *fx = p.fx.data(), *fy = p.fy.data(), *torque = p.torque.data();
  const double *inv_mass = p.inv_mass.data(), *inv_inertia = p.inv_inertia.data();
  const auto kick = [&](long q) {
    vx[q] += fx[q] * inv_mass[q] * half;
    vy[q] += fy[q] * inv_mass[q] * half;
    omega[q] += torque[q] * inv_inertia[q] * half;
  };
  if (active_.all) {
#pragma omp simd
    for (long q = lo; q < hi; ++q) kick(q);
  } else {
    for (long a = lo; a < hi; ++a) kick(active_.particles[a]);
  }
}

// External loads do work at the half-step velocity (sequential: deterministic).
void Simulation::addExternalWork() {
  const ParticleArrays& p = w_.particles;
  const double dt = params_.time_step;
  for (const ParticleArrays::ExternalLoad& l : p.external_loads)
    if (l.fx != 0 || l.fy != 0 || l.torque != 0)
      state_.external_work += dt * (l.fx * p.vx[l.disc] + l.fy * p.vy[l.disc] + l.torque * p.omega[l.disc]);
}


void Simulation::checkInvariants() {
  if (overlap_excess_ <= 0) return;
  // Find the worst particle only now (rare): scan pairs and tool contacts in order.
  const ParticleArrays& p = w_.particles;
  long worst_particle = -1, worst_partner = -1;  // partner -2: the tool
  double worst = 0;
  for (std::size_t k = 0; k < w_.pairs.size(); ++k) {
    const auto i = w_.pairs.i[k], j = w_.pairs.j[k];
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
  s << "overlap of " << worst << " radii with "
    << (worst_partner == -2 ? std::string("the tool") : "particle " + std::to_string(worst_partner))
    << " exceeds numerics.max_overlap_fraction = " << params_.max_overlap_fraction
    << " (contact too soft for the load, or time step too large)";
  throw SimulationError(state_.steps, worst_particle, s.str());
}

Vec2 Simulation::fromToolEdge(std::int32_t k) const {
  if (!w_.tool.shape) return Vec2(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
  const ParticleArrays& p = w_.particles;
  const std::int32_t i = w_.bonds.i[k], j = w_.bonds.j[k];
  return Vec2(0.5 * (p.x[i] + p.x[j]), 0.5 * (p.y[i] + p.y[j])) - w_.tool.position;
}

// J, stored in the disc-disc and tool contacts: their normal springs and tangential springs.
template <class Law>
double Simulation::contactEnergy() const {
  const ParticleArrays& p = w_.particles;
  const PairList& c = w_.pairs;
  double e = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto i = c.i[k], j = c.j[k];
    if (p.asleep[i] == kLeftDomain || p.asleep[j] == kLeftDomain) continue;  // out of the model
    const ContactParams& law = w_.contactLawFor(c.bond[k]);
    const double ri = p.radius[i], rj = p.radius[j];
    const double set = c.bond[k] >= 0 ? w_.bonds.face_set[c.bond[k]] : 0.0;
    const double overlap = ri + rj - set - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    if (overlap > 0) e += Law::normalEnergy(c.bond[k] >= 0, overlap, (ri + rj) / (ri * rj), law);
    e += Law::springEnergy(c.spring[k], law);
  }
  if (w_.tool.shape) {
    const ContactParams& tl = w_.tool.contact;
    for (const auto i : w_.tool.candidates) {
      const double overlap =
          p.radius[i] - w_.tool.shape->proximity(Vec2(p.x[i], p.y[i]) - w_.tool.position).distance;
      if (overlap > 0) e += Law::normalEnergy(false, overlap, 1 / p.radius[i], tl);
      e += Law::springEnergy(w_.tool.spring[i], tl);
    }
  }
  return e;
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
  e.contact = withContactLaw(contact_law_, [&](auto law) { return contactEnergy<decltype(law)>(); });
  const BoundaryAnchors& a = w_.boundary;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::int32_t i = a.disc[k];
    const Sym2& c = a.spring[k];
    const double ux = p.x[i] - a.rest_x[k], uy = p.y[i] - a.rest_y[k];
    e.boundary_spring += 0.5 * (c.xx * ux * ux + 2 * c.xy * ux * uy + c.yy * uy * uy);
    e.boundary_absorbed += a.absorbed[k];
  }
  e.damping_dissipated += state_.tool_damping_dissipated;
  e.friction_dissipated += state_.tool_friction_dissipated;
  e.fracture = state_.fracture;
  e.fracture_dissipated = state_.fracture.total();
  e.tool_work = state_.tool_work;
  e.external_work = state_.external_work;
  e.outflow = state_.outflow.energy;
  return e;
}

}  // namespace chipdem
