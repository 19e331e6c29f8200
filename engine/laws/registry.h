#pragma once
// The registry of interaction laws, by lower-case name (LAMMPS style): the bond law, and the
// contact laws of the lists in engine/laws/contact_laws.h (each law's name and description
// are its own). `chipdem run --list-models` prints it; scene validation takes the allowed
// names from it (law_names.cpp).
#include <string>
#include <vector>

namespace chipdem {

enum class LawCategory { Bond, NormalContact, TangentialContact, CohesiveContact };

struct LawEntry {
  LawCategory category;
  std::string name;
  std::string description;
};

const std::vector<LawEntry>& lawRegistry();
std::vector<std::string> lawNames(LawCategory category);
std::string describeLawRegistry();  // human-readable table

}  // namespace chipdem
