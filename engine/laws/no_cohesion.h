#pragma once
// The cohesive part of a contact law that has none: unbonded discs never attract.
// A cohesive part says whether it attracts (kAttracts: the contact loop adds nothing
// otherwise), and gives its attraction, N (subtracted from the normal force), and its
// energy, J, at an overlap.
#include "engine/laws/contact_params.h"

namespace chipdem {

struct NoCohesion {
  static constexpr const char* name = "none";
  static constexpr const char* description = "no attraction between unbonded discs";
  static constexpr bool kAttracts = false;
  static double force(double /*overlap*/, const ContactParams&) { return 0.0; }
  static double energy(double /*overlap*/, const ContactParams&) { return 0.0; }
};

}  // namespace chipdem
