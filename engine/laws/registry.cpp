#include "engine/laws/registry.h"

#include <sstream>

#include "engine/laws/contact_laws.h"

namespace chipdem {
namespace {

// One entry per law of the list, in its order.
template <class... Laws>
void addEntries(std::vector<LawEntry>& entries, LawCategory category, LawList<Laws...>) {
  (entries.push_back({category, Laws::name, Laws::description}), ...);
}

std::vector<LawEntry> buildRegistry() {
  std::vector<LawEntry> entries = {
      {LawCategory::Bond, "beam",
       "2-D Euler-Bernoulli cohesive beam (Andre et al. 2012): axial, shear and end moments; "
       "breaks on max normal stress (axial + bending) or peak shear stress; Kelvin-Voigt damping"},
  };
  addEntries(entries, LawCategory::NormalContact, NormalContactLaws{});
  addEntries(entries, LawCategory::TangentialContact, TangentialContactLaws{});
  addEntries(entries, LawCategory::CohesiveContact, CohesiveContactLaws{});
  return entries;
}

}  // namespace

const std::vector<LawEntry>& lawRegistry() {
  static const std::vector<LawEntry> entries = buildRegistry();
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
