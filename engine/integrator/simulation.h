#pragma once
// The time step: velocity Verlet as a fixed sequence of named phases (LAMMPS style).
#include <array>
#include <cstdint>
#include <exception>
#include <functional>
#include <vector>

#include "engine/team/force_balancer.h"
#include "engine/integrator/outflow.h"
#include "engine/team/phase_times.h"
#include "engine/geometry/cell_list.h"
#include "engine/integrator/sleep.h"
#include "engine/team/team_barrier.h"
#include "engine/world/world.h"

namespace chipdem {

struct SimulationParams {
  double time_step = 0;             // s
  double global_damping = 0;        // 1/s, mass-proportional viscous damping
  double skin = 0;                  // m, Verlet skin of the pair and tool lists
  double max_overlap_fraction = 0.5;  // of the smaller radius
  SleepParams sleep;                // far-field discs frozen (off by default)
  OutflowBoundary outflow;          // discs crossing it leave the model (off by default)
};

// The fracture account, J: the energy under the bonds' softening lines, by mode (an increment
// split by its mode-II share), and of crushing; and what bonds released beyond those lines (a
// step's discreteness while damage grows, and the whole stored energy of a brittle rupture).
struct FractureAccount {
  double mode_I = 0, mode_II = 0, crushing = 0, released = 0;
  double softening() const { return mode_I + mode_II + crushing; }
  double total() const { return softening() + released; }
  void add(const FractureAccount& a) {
    mode_I += a.mode_I;
    mode_II += a.mode_II;
    crushing += a.crushing;
    released += a.released;
  }
};

struct EnergySnapshot {
  double kinetic = 0, bond = 0, contact = 0;  // J, stored
  double boundary_spring = 0;                 // J, stored in the absorbing sides' springs
  double boundary_absorbed = 0;               // J, taken out by the absorbing sides' dashpots
  double damping_dissipated = 0, friction_dissipated = 0, fracture_dissipated = 0;  // J
  double tool_work = 0, external_work = 0;    // J, done on the particles
  double outflow = 0;                         // J, carried out through the outflow boundary
  FractureAccount fracture;                   // fracture_dissipated by part
  double stored() const { return kinetic + bond + contact + boundary_spring; }
  double dissipated() const { return damping_dissipated + friction_dissipated + fracture_dissipated; }
  // |stored + dissipated + outflow + boundary_absorbed - work| relative to the larger of work and the accounted sum.
  double balanceError(double initial_stored) const;
};

struct BrokenBondEvent {
  std::int32_t bond;
  double time;
};

inline constexpr std::array<const char*, 8> kStepPhases = {
    "kick-half-and-drift", "move-tool",      "update-neighbour-lists", "bond-forces",
    "tool-forces",         "contact-forces", "gather-forces-and-kick-half", "check-invariants"};

// The Simulation's own state between steps (the World holds the rest): what a checkpoint needs
// to continue bit for bit. The list-build positions decide when the next rebuild happens.
struct SimulationState {
  double time = 0;
  long steps = 0, list_builds = 0;
  StaggeredVector<double> x_at_build, y_at_build;
  FractureAccount fracture;
  double tool_work = 0, external_work = 0;
  double tool_friction_dissipated = 0, tool_damping_dissipated = 0;
  long active_particle_steps = 0;
  OutflowAccount outflow;
};

class Simulation {
 public:
  Simulation(World& world, const SimulationParams& params);

  void step();
  // Up to `steps` steps with one team of threads; after_step runs after each on one thread
  // (the others wait) and returns false to stop there. An exception from a step or from
  // after_step ends the call and propagates, as from step().
  void advance(long steps, const std::function<bool()>& after_step);
  double time() const { return state_.time; }
  long steps() const { return state_.steps; }
  const SimulationParams& params() const { return params_; }
  EnergySnapshot energy() const;
  // Bonds broken in the last step, ascending.
  const std::vector<BrokenBondEvent>& lastBroken() const { return last_broken_; }
  long neighbourListBuilds() const { return state_.list_builds; }
  // The part of energy().fracture_dissipated under the bonds' softening lines, J.
  double softeningDissipated() const { return state_.fracture.softening(); }
  const FractureAccount& fracture() const { return state_.fracture; }
  // Bond k's midpoint from the tool's local origin (its edge on the machined surface), m; NaN
  // without a tool.
  Vec2 fromToolEdge(std::int32_t k) const;
  // Sum over the steps of the discs integrated (all of them unless some sleep).
  long activeParticleSteps() const { return state_.active_particle_steps; }
  const ActiveSets& activeSets() const { return active_; }
  // Takes the discs outside the outflow boundary out of the model (engine/integrator/outflow.h) between
  // steps, and recomputes the forces without them (no time passes); the step does the same at
  // every list build. Throws SimulationError for a disc faster than the boundary's speed bound.
  // Returns the number of discs taken out.
  long applyOutflowBoundary();
  const OutflowAccount& outflow() const { return state_.outflow; }
  // Each thread's time per phase of the steps from now on (phase_times.h); off by default.
  void enablePhaseTimes(bool on);
  PhaseTimesReport phaseTimes() const { return phase_clock_.report(); }
  void clearPhaseTimes() { phase_clock_.clear(); }
  SimulationState saveState() const;
  // Continues from a saved state; the World must hold the matching particle, bond, pair and
  // tool state (throws std::invalid_argument when the sizes do not fit).
  void restoreState(const SimulationState& s);

 private:
  // Phases; the *Chunk ones run on every thread of the step's one parallel region, each on
  // its contiguous share of the (awake) elements.
  // What a step's team shares besides the World: written before a barrier, read after it.
  struct StepShared {
    std::exception_ptr failure;  // of the list update
    long first_bad = -1;         // the first disc whose position is not finite
    int team = 1;
    double sleeping_disp_sq = 0;  // m^2, as before the step
    Vec2 tool_at_candidates{0, 0}, tool_before{0, 0};
  };
  bool wantsTeam() const;  // more than one thread allowed and enough awake discs
  void beginStep(StepShared& shared);  // serial, before the team
  void stepInTeam(int t, int threads, StepShared& shared);
  void endStep(const StepShared& shared);  // serial, after the team
  void driftChunk(int t, int threads);
  long firstBadDisc(int threads) const;  // first non-finite disc after the drift, or -1
  double maxDisplacementSq(int threads, double sleeping_disp_sq) const;  // since the last list build
  void moveTool();
  struct ListUpdate {
    bool pairs, tool;
  };
  ListUpdate listUpdateNeeded(double max_disp_sq, const Vec2& tool_at_candidates) const;
  void addExternalWork();
  void bondChunk(int t, int threads);
  template <bool kMayShare, bool kPartial, bool kStress>
  void bondLoop(int t, int threads);
  void resetForceSums();       // the constructor's: zero sums, the external loads added
  void addExternalLoadsToChunk(long lo, long hi);  // the drift chunk's discs (awake positions)
  // The absorbing sides' dashpot and spring forces on the chunk's discs; with `book`, the
  // dashpots' dissipation over the step too (at the half-step velocity, as damping's).
  void addBoundaryForcesToChunk(long lo, long hi, bool book);
  void addDeferredTerms(long lo, long hi);  // into the gather chunk's discs
  template <class Term>
  void addDeferred(const std::vector<Term>& terms, std::int32_t first, std::int32_t last);
  void sizeToolTerms();
  void toolChunk(int t, int threads);
  template <class Law>
  void toolContact(std::size_t ci);
  void sumToolTerms();
  int toolSummingThread(int threads) const;
  void toolCandidateChunk(int t, int threads, long& lo, long& hi) const;
  std::int32_t firstDiscOf(int t, int threads) const;  // of thread t's share of the work
  // Of n positions whose discs ascend (discAt(k)), the first at or after thread t's first disc:
  // 0 for thread 0, n past the last thread. Where t's share of those elements starts.
  template <class DiscAt>
  long firstPositionOf(int t, int threads, long n, DiscAt discAt) const {
    if (t == 0) return 0;
    if (t >= threads) return n;
    const std::int32_t first = firstDiscOf(t, threads);
    long lo = 0, hi = n;
    while (lo < hi) {
      const long mid = (lo + hi) / 2;
      if (discAt(mid) < first) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
  void discChunkOf(int t, int threads, long& lo, long& hi) const;  // awake positions
  void updateBalancer(int team);
  long contactChunkStart(int t, int threads) const;  // the first (awake) pair of thread t
  void contactChunk(int t, int threads);
  struct SharedContactTerm;
  template <class Law, bool kCracks, bool kPartial, bool kStress, class PairAt, class Owns>
  double contactLoop(long lo, long hi, PairAt pair, Owns owns, std::vector<SharedContactTerm>& deferred);
  void gatherAndKickRange(long lo, long hi, bool kick, bool waiting_terms);  // awake positions
  template <bool partial, bool kStress>
  void gatherAndKickLoop(long lo, long hi, bool kick);
  long earlyGatherStart(int t, int threads, long lo, long hi) const;
  void rebuildReaches();
  void kickChunk(long lo, long hi);
  void forcesInRegion(int t, int threads, bool kick);
  void finishForces();
  void checkInvariants();
  template <class Law>
  double contactEnergy() const;  // J, for energy()
  void computeForces(bool kick);  // with a parallel region of its own (the constructor's call)
  void computeForcesInPlace();    // computeForces(false) with no time passing
  void sizeThreadScratch();
  void clearThreadLists();

  long takeOutDiscsOutside();  // the outflow boundary without the rebuild that must follow
  void rebuildPairs();
  // The rebuild's parts (engine/integrator/pair_rebuild.cpp).
  struct PairRebuildPart;
  void rebuildListsInTeam(int t, int threads, ListUpdate update, StepShared& shared);
  void pairSearchRange(int t, int threads, long& lo, long& hi) const;
  void beginPairRebuild();
  void findPairsOfDiscs(PairRebuildPart& part, long lo, long hi) const;
  void finishPairRebuild(int threads);
  void rebuildToolCandidates();
  void rebuildGatherIndex();
  void addBrokenBondPairs();
  double pairContact(long k);
  std::int32_t bondBetween(std::int32_t a, std::int32_t b) const;
  double pairDashpot(std::int32_t a, std::int32_t b, std::int32_t bond) const;
  long activeParticleCount() const {
    return active_.all ? static_cast<long>(w_.particles.size()) : static_cast<long>(active_.particles.size());
  }
  // Index of the a-th awake disc (bond, pair): the identity while everything is awake.
  std::int32_t activeParticle(long a) const { return active_.all ? a : active_.particles[a]; }

  World& w_;
  SimulationParams params_;
  // The composition of contact laws the loops are compiled for, chosen once from the World's
  // (engine/laws/contact_laws.h: withContactLaw).
  ContactLawChoice contact_law_;
  // Time, counters, list-build positions and the energy accounts not held per particle: what a
  // checkpoint saves (saveState).
  SimulationState state_;
  std::vector<BrokenBondEvent> last_broken_;
  struct BreakRecord {
    std::int32_t bond;
    double released_energy;  // J
    FailureMode mode;
    double axial_stress, bending_stress;  // Pa, of the undamaged section at rupture
    double damage;                        // the larger of its two damages before this step
  };
  // The bond loop adds each bond's force, torques and damping straight into its discs' sums
  // (p.fx, p.fy, p.torque, p.damping_dissipated), in bond order: the order the gather summed them
  // in. A disc that some earlier thread's bonds also reach is shared: its terms wait in the
  // thread's list and the gather adds them in thread order, then bond order (the same order).
  // Discs first .. last (first > last: none).
  struct DiscSpan {
    std::int32_t first = 1, last = 0;
    bool meets(std::int32_t lo, std::int32_t hi) const { return first <= last && first <= hi && last >= lo; }
  };
  template <class Term>
  static DiscSpan discSpanOf(const std::vector<Term>& terms);
  struct SharedBondTerm {
    std::int32_t disc;
    double fx, fy, torque, dissipated;  // N, N, N m, J
    double stress_transverse, stress_shear;  // N m: the bond's term of the disc stress (x V)
  };
  // The contact phase adds each contact's terms straight into its discs' sums, in pair order,
  // where the thread owns the disc (engine/integrator/contact_phase.cpp); the others wait here, and
  // the gather adds them after the bonds' shared terms, in thread order, then the terms of
  // the pairs that joined after the phase (bonds broken in the step).
  struct SharedContactTerm {
    std::int32_t disc;
    double fx, fy, torque, dissipated, friction;  // N, N, N m, J (damping), J (friction)
    double stress_transverse, stress_shear;       // N m: the contact's term of the disc stress
  };
  // One thread's part of a contact-list rebuild: the pairs of its discs, in (i, j) order.
  struct PairRebuildPart {
    std::vector<CandidatePair> found;
    std::vector<std::int32_t> neighbours;  // the grid query's scratch
    std::vector<std::int32_t> bond;
    std::vector<double> spring, dashpot;
    std::exception_ptr failure;
  };
  // What each thread of the team writes in a step, a cache line apart from the next thread's:
  // two cores writing into one line pass it back and forth at each write.
  struct alignas(64) ThreadScratch {
    std::vector<BreakRecord> broken;
    std::vector<FractureAccount> softened;  // by bond, where its damage grew
    std::vector<SharedBondTerm> shared_bonds;
    std::vector<SharedContactTerm> shared_contacts;
    double disp_sq = 0;  // the drift's largest displacement since the list build, squared, m^2
    long first_bad = 0;  // the drift's first disc whose position is not finite (LONG_MAX: none)
    double excess = 0;   // the contacts' largest overlap beyond max_overlap_fraction, m
    double work_seconds = 0;  // the thread's forces and early gather in the step, s (the balancer's)
    // The discs the two term lists reach, so that a thread skips a list with none of its own:
    // reading another core's list costs its lines twice (there, and back at its next write).
    DiscSpan bond_terms_reach, contact_terms_reach;
    PairRebuildPart pair_part;
  };
  std::vector<ThreadScratch> thread_;
  std::vector<SharedContactTerm> joined_terms_;
  // The bonds' terms of each disc's fibre-plane traction times its volume, N m (only when
  // disc_stress_); the gather adds the contacts' and the tool's, divides and zeroes them.
  StaggeredVector<double> bond_stress_transverse_, bond_stress_shear_;
  double tool_overlap_excess_ = 0;  // m
  // Per tool candidate, this step: its terms of the tool's sums (engine/integrator/tool_phase.cpp).
  struct ToolTerms {
    std::vector<double> work, damping, friction;  // J
    std::vector<double> excess;                   // overlap beyond the limit, m
    std::vector<double> contour_s;                // m along the contour; NaN: off it
    std::vector<double> normal_force, tangential_force;  // N
  } tool_terms_;
  std::vector<std::int32_t> index_fill_;  // scratch of rebuildGatherIndex
  CellGrid pair_grid_;                    // the rebuild's cells, read by every thread
  // The largest disc j of the bonds (pairs) up to each one, in list order: how far into the
  // later threads' discs the earlier threads' terms reach (early_gather.cpp).
  std::vector<std::int32_t> bond_reach_, pair_reach_;
  std::vector<CandidatePair> added_;      // scratch of addBrokenBondPairs
  double overlap_excess_ = 0;  // of the last step, m
  SleepController sleep_;
  ActiveSets active_;
  double sleeping_max_disp_sq_ = 0;  // of the sleeping discs since the last list build
  TeamBarrier team_barrier_;  // the step's barriers (team_barrier.h)
  PhaseClock phase_clock_;    // --phase-times
  ForceBalancer balancer_;  // the team's split of the bonds, discs and pairs (force_balancer.h)
  std::vector<double> seconds_by_thread_;  // scratch of its update
  bool disc_stress_ = false;  // some bond type fails on the disc stress (engine/world/disc_stress.h)
};

}  // namespace chipdem
