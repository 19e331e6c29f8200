#include "engine/laws/law_names.h"

#include "engine/laws/registry.h"

namespace chipdem {

std::vector<std::string> bondLawNames() { return lawNames(LawCategory::Bond); }
std::vector<std::string> normalContactLawNames() { return lawNames(LawCategory::NormalContact); }
std::vector<std::string> tangentialContactLawNames() {
  return lawNames(LawCategory::TangentialContact);
}
std::vector<std::string> cohesiveContactLawNames() { return lawNames(LawCategory::CohesiveContact); }

}  // namespace chipdem
