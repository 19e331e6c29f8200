#include "engine/laws/law_names.h"

namespace chipdem {

std::vector<std::string> bondLawNames() { return {"beam"}; }
std::vector<std::string> normalContactLawNames() { return {"linear-dashpot"}; }
std::vector<std::string> tangentialContactLawNames() { return {"incremental-coulomb"}; }
std::vector<std::string> cohesiveContactLawNames() { return {"none"}; }

}  // namespace chipdem
