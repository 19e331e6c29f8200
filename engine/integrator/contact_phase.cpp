// The contact phase of Simulation::step: every listed pair's force, torques and dissipation,
// added straight into its two discs' sums (no per-pair output for a gather to read back).
//
// Each disc's sum must come out the same for any thread count: the drift's start (external
// load), then its bonds in bond order, then its contacts in pair order (then the gather's
// global damping and tool). A thread adds a contact's term into a disc's sums only when it
// owns the disc (ContactOwner): no other thread adds to them in this phase and no earlier term
// of the disc waits for the gather. Otherwise the term waits in the thread's list, and the
// gather adds the lists in thread order after the bonds' waiting terms; so the order is the
// same as on one thread, where every disc is owned.
#include <algorithm>
#include <climits>
#include <type_traits>

#include "engine/laws/contact_laws.h"
#include "engine/world/disc_stress.h"
#include "engine/integrator/simulation.h"

namespace chipdem {
namespace {

// Whether thread t may add contact terms into disc q's sums. Its first pair is in t's chunk of
// pairs (no earlier thread has its pairs; a later one defers), and either it has no bonds or
// all of them lie in t's chunk of bonds, which t's bond loop, before its contacts, added
// straight into the sums (thread 0 adds all of its chunk's; a later thread those whose disc's
// first bond is in its chunk: Simulation::bondLoop).
struct ContactOwner {
  const std::int32_t *pair_offset, *pair_incidence, *bond_offset, *bond_incidence;
  long first_pair, bond_first, bond_end;
  bool operator()(std::int32_t q) const {
    if ((pair_incidence[pair_offset[q]] >> 1) < first_pair) return false;
    const std::int32_t b0 = bond_offset[q], b1 = bond_offset[q + 1];
    return b0 == b1 ||
           ((bond_incidence[b0] >> 1) >= bond_first && (bond_incidence[b1 - 1] >> 1) < bond_end);
  }
};

// On one thread every disc is owned.
struct OwnsAll {
  bool operator()(std::int32_t) const { return true; }
};
// The pairs that join after the phase (bonds broken in the step): every term waits.
struct OwnsNone {
  bool operator()(std::int32_t) const { return false; }
};

// fn(std::bool_constant<a>, std::bool_constant<b>, std::bool_constant<c>): one compiled loop
// per case.
template <class Fn>
auto withFlags(bool a, bool b, bool c, Fn&& fn) {
  const auto pick = [](bool v, auto&& f) { return v ? f(std::true_type{}) : f(std::false_type{}); };
  return pick(a, [&](auto x) {
    return pick(b, [&](auto y) { return pick(c, [&](auto z) { return fn(x, y, z); }); });
  });
}

}  // namespace

// The forces of pairs pair(lo) .. pair(hi - 1) under the contact law Law (ComposedContactLaw:
// crack faces, kCracks, with the linear law's bilinear spring); returns the largest overlap beyond
// max_overlap_fraction times the smaller radius, m (0 when none is beyond).
// kCracks: some pair has a crack-face law (else every pair has the particles' law, read once).
// kPartial: some discs sleep: a sleeping end gets nothing and its awake partner books the
// whole dissipation. kStress: the contacts' terms of the disc stress, and each pair's force
// kept for discStress. The arrays' base pointers are locals: the stores cannot change them.
// Both ends' sums go through memory: keeping disc i's in registers over its run of pairs
// (the list is sorted by i) spilled them, and cost 18 % more instructions.
template <class Law, bool kCracks, bool kPartial, bool kStress, class PairAt, class Owns>
double Simulation::contactLoop(long lo, long hi, PairAt pair, Owns owns,
                               std::vector<SharedContactTerm>& deferred) {
  ParticleArrays& p = w_.particles;
  PairList& c = w_.pairs;
  const double dt = params_.time_step, overlap_limit = params_.max_overlap_fraction;
  const double *x = p.x.data(), *y = p.y.data(), *vx = p.vx.data(), *vy = p.vy.data();
  const double *omega = p.omega.data(), *radius = p.radius.data(), *dashpot = c.dashpot.data();
  const std::uint8_t* asleep = p.asleep.data();
  const std::int32_t *pi = c.i.data(), *pj = c.j.data(), *bond = c.bond.data();
  const double* face_set = w_.bonds.face_set.data();
  double* spring = c.spring.data();
  double *fx = p.fx.data(), *fy = p.fy.data(), *torque = p.torque.data();
  double *damping = p.damping_dissipated.data(), *friction = p.friction_dissipated.data();
  double *stress_t = bond_stress_transverse_.data(), *stress_s = bond_stress_shear_.data();
  double *pair_fx = c.force_x.data(), *pair_fy = c.force_y.data();
  const ContactParams particle_law = w_.particle_contact;
  const Vec2 fibre = w_.fibre_direction;
  const auto lawOf = [&](long k) -> const ContactParams& {
    return kCracks ? w_.contactLawFor(bond[k]) : particle_law;
  };
  // A term of disc q: into its sums (owned) or waiting for the gather.
  const auto add = [&](std::int32_t q, bool owned, double tfx, double tfy, double ttq, double tdamp,
                       double tfric, FibreFrameStress ts) {
    if (!owned) {
      deferred.push_back({q, tfx, tfy, ttq, tdamp, tfric, ts.transverse, ts.shear});
      return;
    }
    fx[q] += tfx;
    fy[q] += tfy;
    torque[q] += ttq;
    damping[q] += tdamp;
    friction[q] += tfric;
    if (kStress) {
      stress_t[q] += ts.transverse;
      stress_s[q] += ts.shear;
    }
  };
  constexpr FibreFrameStress kNoStress{0, 0};
  double excess = 0;
  for (long a = lo; a < hi; ++a) {
    const long k = pair(a);
    const std::int32_t i = pi[k], j = pj[k];
    const bool i_awake = !(kPartial && asleep[i]), j_awake = !(kPartial && asleep[j]);
    // Each end's share of the dissipation: all of it next to a sleeping disc.
    const double share_i = j_awake ? 0.5 : 1.0, share_j = i_awake ? 0.5 : 1.0;
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double ri = radius[i], rj = radius[j], reach = ri + rj;
    // A broken bond's faces touch from their set on (BondArrays::face_set; 0 for all others).
    const double set = kCracks && bond[k] >= 0 ? face_set[bond[k]] : 0.0;
    const double touch = reach - set;
    const double dist_sq = dx * dx + dy * dy;
    if (dist_sq >= touch * touch) {
      if (kStress) pair_fx[k] = pair_fy[k] = 0;
      // Separation releases the tangential spring.
      if (spring[k] != 0) {
        const double work = Law::springEnergy(spring[k], lawOf(k));
        spring[k] = 0;
        if (i_awake) add(i, owns(i), 0, 0, 0, 0, share_i * work, kNoStress);
        if (j_awake) add(j, owns(j), 0, 0, 0, 0, share_j * work, kNoStress);
      }
      continue;
    }
    const ContactParams& law = lawOf(k);
    const double dist = std::sqrt(dist_sq), inv_dist = 1 / dist;
    const double overlap = reach - dist;  // the discs' (the lever arms' and the bound's)
    const double face_overlap = overlap - set;  // the faces'
    // Normal n from i to j and tangent t = perp(n), in scalars (one division).
    const double nx = dx * inv_dist, ny = dy * inv_dist, tx = -ny, ty = nx;
    // Contact point mid-overlap: lever arms sum to the centre distance, so the pair's torques
    // conserve angular momentum exactly.
    const double arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
    const double spin = omega[j] * arm_j + omega[i] * arm_i;
    const double vrx = (vx[j] - vx[i]) - spin * tx, vry = (vy[j] - vy[i]) - spin * ty;
    // Curvature 1/R*: for a law that ignores it the division is dead code, left out.
    const NormalContact contact{face_overlap, -(vrx * nx + vry * ny), dashpot[k], reach / (ri * rj)};
    const ContactForces forces =
        Law::evaluate(kCracks && bond[k] >= 0, contact, spring[k], vrx * tx + vry * ty, dt, law);
    const NormalResult& fn = forces.normal;
    const TangentialResult& ft = forces.tangential;
    spring[k] = ft.spring;
    const Vec2 f(fn.force * nx + ft.force * tx, fn.force * ny + ft.force * ty);  // on j
    const double damped = fn.damping_power * dt;
    if (kStress) {
      pair_fx[k] = f.x();
      pair_fy[k] = f.y();
    }
    // A contact acts mid-overlap, at arm_i along n from i and arm_j against n from j: both
    // ends give -arm n (x) f_j.
    if (i_awake)
      add(i, owns(i), -f.x(), -f.y(), -arm_i * ft.force, share_i * damped, share_i * ft.friction_work,
          kStress ? fibrePlaneTerm(Vec2(-arm_i * nx, -arm_i * ny), f, fibre) : kNoStress);
    if (j_awake)
      add(j, owns(j), f.x(), f.y(), -arm_j * ft.force, share_j * damped, share_j * ft.friction_work,
          kStress ? fibrePlaneTerm(Vec2(-arm_j * nx, -arm_j * ny), f, fibre) : kNoStress);
    // No division: the overlap is checked against the limit, and only a step beyond it looks
    // for the worst pair (checkInvariants).
    excess = std::max(excess, overlap - overlap_limit * std::min(ri, rj));
  }
  return excess;
}

// The thread's pairs start where its share of the discs does (Simulation::firstDiscOf): at the
// first pair (sorted by i) whose disc i is at or after it. Split by count instead, a thread's
// pairs would reach the other thread's discs wherever contacts crowd (a free surface, the
// chip): their terms would wait for the gather, and the discs' cache lines would travel
// between the cores every step. Any split gives the same sums (ContactOwner).
long Simulation::contactChunkStart(int t, int threads) const {
  const long n = static_cast<long>(active_.all ? w_.pairs.size() : active_.pairs.size());
  const std::int32_t* pi = w_.pairs.i.data();
  const std::int32_t* awake = active_.pairs.data();
  const bool all = active_.all;
  return firstPositionOf(t, threads, n, [pi, awake, all](long a) { return pi[all ? a : awake[a]]; });
}

void Simulation::contactChunk(int t, int threads) {
  const long lo = contactChunkStart(t, threads), hi = std::max(lo, contactChunkStart(t + 1, threads));
  const std::int32_t* awake = active_.pairs.data();
  std::vector<SharedContactTerm>& deferred = thread_[t].shared_contacts;
  double& excess = thread_[t].excess;
  if (lo >= hi) {
    excess = 0;
    return;
  }
  // This thread's chunk of bonds, as the bond loop takes it.
  const long m = static_cast<long>(active_.all ? w_.bonds.size() : active_.bonds.size());
  long bond_lo, bond_hi;
  balancer_.chunkOf(m, t, threads, bond_lo, bond_hi);
  const auto bondAt = [&](long a) -> long { return active_.all ? a : active_.bonds[a]; };
  const ContactOwner owner{w_.pairs.offset.data(), w_.pairs.incidence.data(),
                           w_.bond_offset.data(), w_.bond_incidence.data(),
                           active_.all ? lo : awake[lo],
                           t == 0 ? LONG_MIN : (bond_lo < bond_hi ? bondAt(bond_lo) : LONG_MAX),
                           bond_hi < m ? bondAt(bond_hi) : LONG_MAX};
  excess = withContactLaw(contact_law_, [&](auto law) {
    using Law = decltype(law);
    return withFlags(w_.pairs.has_cracks, !active_.all, disc_stress_, [&](auto cracks, auto partial, auto stress) {
      constexpr bool kCracks = decltype(cracks)::value, kPartial = decltype(partial)::value;
      constexpr bool kStress = decltype(stress)::value;
      const auto at = [awake](long a) -> long { return kPartial ? awake[a] : a; };
      return threads == 1 ? contactLoop<Law, kCracks, kPartial, kStress>(lo, hi, at, OwnsAll{}, deferred)
                          : contactLoop<Law, kCracks, kPartial, kStress>(lo, hi, at, owner, deferred);
    });
  });
}

// A pair that joined after the contact phase (its bond broke in this step): its terms wait
// for the gather, after every other contact's.
double Simulation::pairContact(long k) {
  return withContactLaw(contact_law_, [&](auto law) {
    return withFlags(true, !active_.all, disc_stress_, [&](auto, auto partial, auto stress) {
      return contactLoop<decltype(law), true, decltype(partial)::value, decltype(stress)::value>(
          k, k + 1, [](long a) { return a; }, OwnsNone{}, joined_terms_);
    });
  });
}

}  // namespace chipdem
