#pragma once
// A contact law composed of a normal, a tangential and a cohesive part (as MercuryDPM composes
// its species). Each part is a small value type of static functions; the composition is a type,
// so the pair loops are compiled once per combination with every call inlined (no virtual call
// per contact; engine/laws/contact_laws.h lists the parts and picks the composition a run uses).
//
// Crack faces (pairs whose bond broke) always touch with the linear law's bilinear spring
// (World::crack_contact): it hands on a compressed bond's force and energy unchanged. The
// scene's normal law is for the other disc-disc contacts and the tool's.
#include <type_traits>

#include "engine/laws/contact_params.h"
#include "engine/laws/linear_dashpot_normal.h"

namespace chipdem {

using CrackFaceNormal = LinearDashpotNormal;

struct ContactForces {
  NormalResult normal;
  TangentialResult tangential;
};

template <class Normal, class Tangential, class Cohesive>
struct ComposedContactLaw {
  using NormalPart = Normal;
  using TangentialPart = Tangential;
  using CohesivePart = Cohesive;
  // Whether crack faces need a law of their own (else one code path serves every pair).
  static constexpr bool kCrackFacesDiffer = !std::is_same_v<Normal, CrackFaceNormal>;

  static NormalResult normal(bool crack_face, const NormalContact& c, const ContactParams& p) {
    NormalResult fn = normalPart(crack_face, c, p);
    if constexpr (Cohesive::kAttracts) fn.force -= Cohesive::force(c.overlap, p);
    return fn;
  }
  // The normal, then the tangential part, whose Coulomb limit reads the normal force.
  static ContactForces evaluate(bool crack_face, const NormalContact& c, double spring,
                                double slip_rate, double dt, const ContactParams& p) {
    const NormalResult fn = normal(crack_face, c, p);
    return {fn, Tangential::evaluate(spring, {slip_rate, fn.force, dt}, p)};
  }
  static double dashpot(bool crack_face, double reduced_mass, const ContactParams& p) {
    if (kCrackFacesDiffer && crack_face) return CrackFaceNormal::dashpot(reduced_mass, p);
    return Normal::dashpot(reduced_mass, p);
  }
  // J, stored at this overlap (> 0) by the normal and cohesive parts.
  static double normalEnergy(bool crack_face, double overlap, double curvature, const ContactParams& p) {
    double e = (kCrackFacesDiffer && crack_face) ? CrackFaceNormal::energy(overlap, curvature, p)
                                                 : Normal::energy(overlap, curvature, p);
    if constexpr (Cohesive::kAttracts) e += Cohesive::energy(overlap, p);
    return e;
  }
  static double springEnergy(double spring, const ContactParams& p) {
    return Tangential::springEnergy(spring, p);
  }

 private:
  static NormalResult normalPart(bool crack_face, const NormalContact& c, const ContactParams& p) {
    if (kCrackFacesDiffer && crack_face) return CrackFaceNormal::evaluate(c, p);
    return Normal::evaluate(c, p);
  }
};

}  // namespace chipdem
