#include "engine/laws/registry.h"

#include <sstream>

#include "engine/laws/contact_laws.h"

namespace chipdem {

const std::vector<LawEntry>& lawRegistry() {
  static const std::vector<LawEntry> entries = {
      {LawCategory::Bond, "beam",
       "2-D Euler-Bernoulli cohesive beam (Andre et al. 2012): axial, shear and end moments; "
       "breaks on max normal stress (axial + bending) or peak shear stress; Kelvin-Voigt damping"},
      {LawCategory::NormalContact, LinearDashpotNormal::name,
       "F_n = K delta + 2 alpha sqrt(K M_eq) d(delta)/dt, repulsive only (Iliescu et al. 2010)"},
      {LawCategory::TangentialContact, IncrementalCoulombTangential::name,
       "incremental spring K_t with history per contact, Coulomb limit mu F_n"},
      {LawCategory::CohesiveContact, NoCohesion::name, "no attraction between unbonded discs"},
  };
  return entries;
}

std::vector<std::string> lawNames(LawCategory category) {
  std::vector<std::string> names;
  for (const LawEntry& e : lawRegistry())
    if (e.category == category) names.push_back(e.name);
  return names;
}

std::string describeLawRegistry() {
  static const char* headings[] = {"bond laws (bonds.law)", "normal contact laws (contacts.normal_law)",
                                   "tangential contact laws (contacts.tangential_law)",
                                   "cohesive contact laws (contacts.cohesive_law)"};
  std::ostringstream s;
  for (int c = 0; c < 4; ++c) {
    s << headings[c] << ":\n";
    for (const LawEntry& e : lawRegistry())
      if (static_cast<int>(e.category) == c) s << "  " << e.name << "  " << e.description << "\n";
  }
  return s.str();
}

}  // namespace chipdem
