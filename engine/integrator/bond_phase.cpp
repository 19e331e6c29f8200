// The bond phase of the step (Simulation::bondChunk): every intact bond's beam law, failure
// rule and softening, its terms added straight into its discs' sums.
#include <array>
#include <limits>
#include <vector>

#include "engine/laws/beam_block.h"
#include "engine/laws/beam_bond.h"
#include "engine/laws/bond_softening.h"
#include "engine/laws/hashin_failure.h"
#include "engine/world/disc_stress.h"
#include "engine/integrator/simulation.h"

namespace chipdem {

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

namespace {

// Per bond type, derived once per phase.
struct BondTypeConstants {
  std::array<BeamSectionConstants, kBondTypeCount> section;
  std::array<StrengthReciprocals, kBondTypeCount> strengths;
  BlockTypeTable block;  // the block's (selectTypeConstants)
  explicit BondTypeConstants(const BondArrays& b) {
    static_assert(kBondTypeCount == 3, "BlockTypeTable holds three types");
    for (int type = 0; type < kBondTypeCount; ++type) {
      section[type] = BeamSectionConstants(b.sections[type]);
      strengths[type] = StrengthReciprocals(b.sections[type]);
      const BeamSectionConstants& c = section[type];
      block.axial_rigidity[type] = c.axial_rigidity;
      block.bending_rigidity[type] = c.bending_rigidity;
      block.damping_time[type] = b.damping_time_by_type[type];
      block.inv_area[type] = c.inv_area;
      block.bending_stress_factor[type] = c.bending_stress_factor;
      block.shear_stress_factor[type] = c.shear_stress_factor;
      const StrengthReciprocals& r = strengths[type];
      const bool hashin = b.sections[type].failure_rule == FailureRule::HashinMatrix;
      block.normal[type] = hashin ? r.transverse : r.tensile;
      block.shear[type] = hashin ? r.in_plane_shear : r.shear;
      block.compressive[type] = r.compressive;
      block.hashin[type] = hashin ? 1.0 : 0.0;
    }
  }
};

// Intact bonds from position a of the chunk's [a, hi) into the block, with their bond indices;
// returns the position after the last one taken. kStress: the discs' traction for the failure
// screen (zero without: no type reads it). plain_ends[n]: plainEnds(i, j) of each bond.
template <bool partial, bool kStress, class PlainEnds>
long fillBlock(const World& w, const std::vector<std::int32_t>& awake,
               const PlainEnds& plainEnds, long a, long hi, BeamBlock& block, std::int8_t* plain_ends,
               std::int32_t* bonds, int& n) {
  const ParticleArrays& p = w.particles;
  const BondArrays& b = w.bonds;
  n = 0;
  for (; a < hi && n < BeamBlock::kSize; ++a) {
    const long k = partial ? awake[a] : a;
    if (b.broken[k]) continue;
    const std::int32_t i = b.i[k], j = b.j[k];
    block.rx[n] = p.x[j] - p.x[i];
    block.ry[n] = p.y[j] - p.y[i];
    block.vx[n] = p.vx[j] - p.vx[i];
    block.vy[n] = p.vy[j] - p.vy[i];
    block.theta_i[n] = p.rotation[i];
    block.theta_j[n] = p.rotation[j];
    block.omega_i[n] = p.omega[i];
    block.omega_j[n] = p.omega[j];
    const BondArrays::RestGeometry& rest = b.rest(k);
    block.dir_x[n] = rest.dir_x;
    block.dir_y[n] = rest.dir_y;
    block.rest_length[n] = rest.length;
    block.type[n] = b.type[k];
    block.peak[n] = b.peak_failure_index[k];
    const FibreFrameStress discs = kStress ? bondFibrePlaneStress(p, i, j) : FibreFrameStress{0, 0};
    block.disc_transverse[n] = discs.transverse;
    block.disc_shear[n] = discs.shear;
    plain_ends[n] = plainEnds(i, j);
    bonds[n++] = static_cast<std::int32_t>(k);
  }
  return a;
}

// Out of line: the rare branch's push_back would keep the bond loop's add from being inlined.
template <class Term>
__attribute__((noinline)) void deferBondTerm(std::vector<Term>& shared, const Term& term) {
  shared.push_back(term);
}

BeamBondInput blockInput(const BeamBlock& block, int m) {
  return {Vec2(block.rx[m], block.ry[m]), Vec2(block.vx[m], block.vy[m]), block.theta_i[m],
          block.theta_j[m], block.omega_i[m], block.omega_j[m], Vec2(block.dir_x[m], block.dir_y[m]),
          block.rest_length[m]};
}

// The undamaged law's result from the block (the energies are not computed: NaN).
BeamBondResult blockResult(const BeamBlock& block, int m) {
  BeamBondResult r;
  r.force_on_j = Vec2(block.fx[m], block.fy[m]);
  r.torque_i = block.torque_i[m];
  r.torque_j = block.torque_j[m];
  r.max_normal_stress = r.effective_max_normal_stress = block.max_normal[m];
  r.min_normal_stress = r.effective_min_normal_stress = block.min_normal[m];
  r.axial_stress = r.effective_axial_stress = block.axial_stress[m];
  r.shear_stress = r.effective_shear_stress = block.shear[m];
  r.energy = r.damageable_energy = r.crushable_energy = std::numeric_limits<double>::quiet_NaN();
  r.dissipation_power = block.dissipation_power[m];
  return r;
}

}  // namespace

// Blocks of bonds: their undamaged laws together (beam_block.h), then one by one in bond order
// the failure rule, softening and the terms into the discs' sums.
template <bool kMayShare, bool kPartial, bool kStress>
void Simulation::bondLoop(int t, int threads) {
  ParticleArrays& p = w_.particles;
  BondArrays& b = w_.bonds;
  constexpr bool partial = kPartial;  // some discs sleep: the loop runs over the awake bonds
  const long count = partial ? static_cast<long>(active_.bonds.size()) : static_cast<long>(b.size());
  const double dt = params_.time_step;
  long lo, hi;
  balancer_.chunkOf(count, t, threads, lo, hi);
  const BondTypeConstants types(b);
  auto& events = thread_[t].broken;
  auto& shared = thread_[t].shared_bonds;
  auto& softened = thread_[t].softened;
  // A disc's incidences are in bond order: it is shared when its first bond lies before this
  // chunk's first one (an earlier thread may add to its sums).
  const long first_bond = lo < hi ? (partial ? active_.bonds[lo] : lo) : 0;
  const auto isShared = [&](std::int32_t q) {
    return kMayShare && (w_.bond_incidence[w_.bond_offset[q]] >> 1) < first_bond;
  };
  double* const sum_fx = p.fx.data();
  double* const sum_fy = p.fy.data();
  double* const sum_torque = p.torque.data();
  double* const sum_dissipated = p.damping_dissipated.data();
  double* const sum_transverse = bond_stress_transverse_.data();
  double* const sum_shear = bond_stress_shear_.data();
  // One end's terms into its disc's sums; a shared disc's wait in the thread's list (addTerms).
  // (The pointers by value: the tight loop below then keeps them in registers.)
  const auto addToSums = [=](std::int32_t q, double fx, double fy, double torque, double dissipated,
                             const FibreFrameStress& stress) {
    sum_fx[q] += fx;
    sum_fy[q] += fy;
    sum_torque[q] += torque;
    sum_dissipated[q] += dissipated;
    if (kStress) {
      sum_transverse[q] += stress.transverse;
      sum_shear[q] += stress.shear;
    }
  };
  const auto addTerms = [&](std::int32_t q, double fx, double fy, double torque, double dissipated,
                            const FibreFrameStress& stress) {
    if (isShared(q)) {
      deferBondTerm(shared, {q, fx, fy, torque, dissipated, stress.transverse, stress.shear});
      return;
    }
    addToSums(q, fx, fy, torque, dissipated, stress);
  };
  // A bond's ends are plain when neither is shared: the awake ones' terms go straight into their
  // sums. The code: kEndI | kEndJ for the awake ends, 0 for a shared end.
  constexpr std::int8_t kEndI = 1, kEndJ = 2;
  const auto plainEnds = [&](std::int32_t i, std::int32_t j) -> std::int8_t {
    if (isShared(i) || isShared(j)) return 0;
    if (!partial) return kEndI | kEndJ;
    return (p.asleep[i] ? 0 : kEndI) | (p.asleep[j] ? 0 : kEndJ);
  };
  BeamBlock block;
  std::int8_t plain_ends[BeamBlock::kSize];
  std::int32_t block_bonds[BeamBlock::kSize];
  double* const peak = b.peak_failure_index.data();
  const std::int32_t* const bond_i = b.i.data();
  const std::int32_t* const bond_j = b.j.data();
  for (long a = lo; a < hi;) {
    int n = 0;
    a = fillBlock<partial, kStress>(w_, active_.bonds, plainEnds, a, hi, block, plain_ends, block_bonds, n);
    selectTypeConstants(block, n, types.block);
    evaluateUndamagedBlock(block, n, w_.fibre_direction.x(), w_.fibre_direction.y());
    screenBlockFailures(block, n);
    // Every other bond, one at a time (out of line: the loop below then holds its pointers in
    // registers).
    const auto outOfBlock = [&](int m) __attribute__((noinline)) {
      const std::int32_t k = block_bonds[m];
      const std::int32_t i = b.i[k], j = b.j[k];
      const int type = b.type[k];
      const BeamSection& section = b.sections[type];
      const bool i_asleep = partial && p.asleep[i], j_asleep = partial && p.asleep[j];
      const StrengthReciprocals& strengths = types.strengths[type];
      // From the undamaged bond's stresses, Pa.
      const auto failureOf = [&](double max_normal, double axial, double shear) {
        return section.failure_rule == FailureRule::BondStress
                   ? failureIndex(max_normal, axial, shear, strengths)
                   : hashinFailureIndex(bondFibrePlaneStress(p, i, j), axial, strengths);
      };
      // The force on j, the end torques and the damping power into the awake ends' sums. Next
      // to a sleeping disc the awake one books the whole of the bond's dissipation, and the
      // sleeping one's sums stay as they fell asleep.
      const auto addBond = [&](double fx, double fy, double torque_i, double torque_j, double power,
                               const FibreFrameStress& stress) {
        if (!i_asleep) addTerms(i, -fx, -fy, torque_i, (j_asleep ? 1.0 : 0.5) * power * dt, stress);
        if (!j_asleep) addTerms(j, fx, fy, torque_j, (i_asleep ? 1.0 : 0.5) * power * dt, stress);
      };
      // The common case first (the block's screen): an undamaged bond within the shortcuts'
      // ranges that stays below its strength (index < 1: neither ruptures nor starts to soften,
      // whatever kappa_f is) takes the block's outputs as they are.
      if (block.quiet[m] != 0) {
        if (block.index[m] > block.peak[m]) b.peak_failure_index[k] = block.index[m];
        addBond(block.fx[m], block.fy[m], block.torque_i[m], block.torque_j[m], block.dissipation_power[m],
                {kStress ? block.stress_transverse[m] : 0.0, kStress ? block.stress_shear[m] : 0.0});
        return;
      }
      const BeamSectionConstants& c = types.section[type];
      const BondDamage before{b.damage[k], b.crush_damage[k]};
      const double tau = b.damping_time_by_type[type];
      // Undamaged and in the shortcuts' ranges: the block's forces stand unless the damage grows
      // (the energies are evaluated only then).
      bool from_block = before.opening == 0 && before.crushing == 0 && !block.general[m];
      BeamBondResult r = from_block ? blockResult(block, m) : evaluateBeamBond(blockInput(block, m), c, tau, before);
      const auto energies = [&]() -> const BeamBondResult& {
        if (from_block) r = evaluateBeamBond(blockInput(block, m), c, tau, before);
        from_block = false;
        return r;
      };
      const FailureIndex f =
          failureOf(r.effective_max_normal_stress, r.effective_axial_stress, r.effective_shear_stress);
      const double peak_before = b.peak_failure_index[k];
      b.peak_failure_index[k] = std::max({peak_before, f.value, f.compression});
      DamageGrowth opening, crushing;
      opening.damage = before.opening;
      crushing.damage = before.crushing;
      if (f.value > 1) {
        const BeamBondResult& e = energies();
        opening = growDamage(f.value, e.damageable_energy,
                             mixedModeToughness(section, f.mode_II_share) * c.area, before.opening);
      }
      if (f.compression > 1) {
        const BeamBondResult& e = energies();
        crushing = growDamage(f.compression, e.crushable_energy, section.crushing_fracture_energy * c.area,
                              before.crushing);
      }
      if (opening.softening + opening.released + crushing.softening + crushing.released > 0)
        softened.push_back({(1 - f.mode_II_share) * opening.softening, f.mode_II_share * opening.softening,
                            crushing.softening, opening.released + crushing.released});
      if (opening.ruptured || crushing.ruptured) {
        const BeamBondResult& e = energies();
        const FailureMode mode = crushing.ruptured && !opening.ruptured ? FailureMode::Compressive : f.mode;
        // The share of its compressive stiffness the section had lost to crushing (all of it when
        // it crushed by softening; none in a brittle crush, which hands on its force).
        const bool crushed_softly =
            mode == FailureMode::Compressive &&
            softens(f.compression, e.crushable_energy, section.crushing_fracture_energy * c.area);
        const double crushed_share = crushed_softly ? 1.0 : crushing.ruptured ? before.crushing : crushing.damage;
        b.broken[k] = crushed_share > 0 ? BondArrays::kBrokenCrushed : BondArrays::kBroken;
        // What the damage left in the parts that did not rupture, less what the faces keep in
        // contact (World::crack_contact, crushed_contact), is released with the bond. Crushed
        // faces take over the force the bond still carried, from their set on (BondArrays::face_set).
        const double stretch = blockInput(block, m).rel_position.norm() - block.rest_length[m];
        const ContactParams& faces = crushed_share > 0 ? w_.crushed_contact[type] : w_.crack_contact[type];
        if (crushed_share > 0 && stretch < 0) {
          const double force_left = (1 - crushed_share) * c.axial_rigidity / block.rest_length[m] * -stretch;
          b.face_set[k] = -stretch - (force_left > 0 ? force_left / faces.normal_stiffness : 0.0);
        }
        const double face_overlap = -stretch - b.face_set[k];
        const double kept = face_overlap > 0 ? normalSpringEnergy(face_overlap, faces) : 0.0;
        const double left = (opening.ruptured ? 0.0 : (1 - opening.damage) * e.damageable_energy) +
                            (crushing.ruptured ? 0.0 : (1 - crushing.damage) * e.crushable_energy);
        const double bending = e.effective_max_normal_stress - e.effective_axial_stress;
        events.push_back({k, left - kept, mode, e.effective_axial_stress, bending,
                          std::max(before.opening, before.crushing)});
        return;
      }
      if (opening.damage > before.opening || crushing.damage > before.crushing) {
        b.damage[k] = opening.damage;
        b.crush_damage[k] = crushing.damage;
        r = evaluateBeamBond(blockInput(block, m), c, tau, {opening.damage, crushing.damage});
        from_block = false;
      }
      // The bond acts at its midpoint: from either end r (x) f = -(x_j - x_i)/2 (x) f_j.
      // The disc stress the stress-based rule reads is the effective one: a damaged bond adds
      // its undamaged force (the block's, in the shortcuts' ranges), so that its index keeps
      // growing with the strain as the bond-stress rule's does and the softening runs to rupture.
      FibreFrameStress stress{0, 0};
      if (kStress) {
        if (from_block || !block.general[m]) {
          stress = {block.stress_transverse[m], block.stress_shear[m]};
        } else {
          const Vec2 undamaged = opening.damage > 0 || crushing.damage > 0
                                     ? evaluateBeamBond(blockInput(block, m), c, tau).force_on_j
                                     : r.force_on_j;
          stress = fibrePlaneTerm(-0.5 * Vec2(block.rx[m], block.ry[m]), undamaged, w_.fibre_direction);
        }
      }
      addBond(r.force_on_j.x(), r.force_on_j.y(), r.torque_i, r.torque_j, r.dissipation_power, stress);
    };
    // The i ends of consecutive bonds of one disc (the bonds are sorted by i) add in registers:
    // the same additions in the same order, stored when the disc changes, before a bond out of
    // the block and at the block's end. A bond's j is never the disc held (j != i).
    std::int32_t run_disc = -1;
    double run_fx = 0, run_fy = 0, run_torque = 0, run_dissipated = 0, run_transverse = 0, run_shear = 0;
    const auto storeRun = [&] {
      if (run_disc < 0) return;
      sum_fx[run_disc] = run_fx;
      sum_fy[run_disc] = run_fy;
      sum_torque[run_disc] = run_torque;
      sum_dissipated[run_disc] = run_dissipated;
      if (kStress) {
        sum_transverse[run_disc] = run_transverse;
        sum_shear[run_disc] = run_shear;
      }
      run_disc = -1;
    };
    const auto startRun = [&](std::int32_t q) {
      run_disc = q;
      run_fx = sum_fx[q];
      run_fy = sum_fy[q];
      run_torque = sum_torque[q];
      run_dissipated = sum_dissipated[q];
      if (kStress) {
        run_transverse = sum_transverse[q];
        run_shear = sum_shear[q];
      }
    };
    const auto addToRun = [&](double fx, double fy, double torque, double dissipated, const FibreFrameStress& stress) {
      run_fx += fx;
      run_fy += fy;
      run_torque += torque;
      run_dissipated += dissipated;
      if (kStress) {
        run_transverse += stress.transverse;
        run_shear += stress.shear;
      }
    };
    // Quiet bonds with plain ends, in runs between the others: the block's outputs into the
    // awake ends' sums (in bond order), and the peak index where it grows.
    for (int m = 0; m < n; ++m) {
      const std::int8_t ends = plain_ends[m];
      if (ends == 0 || block.quiet[m] == 0) {
        storeRun();
        outOfBlock(m);
        continue;
      }
      const std::int32_t k = block_bonds[m], i = bond_i[k], j = bond_j[k];
      const bool i_awake = !partial || (ends & kEndI);
      if (i != run_disc) {
        storeRun();
        if (i_awake) startRun(i);
      }
      if (block.index[m] > block.peak[m]) peak[k] = block.index[m];
      const double fx = block.fx[m], fy = block.fy[m], power = block.dissipation_power[m];
      const FibreFrameStress stress{kStress ? block.stress_transverse[m] : 0.0, kStress ? block.stress_shear[m] : 0.0};
      if (!partial || ends == (kEndI | kEndJ)) {
        const double dissipated = 0.5 * power * dt;
        addToRun(-fx, -fy, block.torque_i[m], dissipated, stress);
        addToSums(j, fx, fy, block.torque_j[m], dissipated, stress);
      } else if (ends == kEndI) {  // next to a sleeping disc the awake one books the whole
        addToRun(-fx, -fy, block.torque_i[m], power * dt, stress);
      } else {
        addToSums(j, fx, fy, block.torque_j[m], power * dt, stress);
      }
    }
    storeRun();
  }
}

}  // namespace chipdem
