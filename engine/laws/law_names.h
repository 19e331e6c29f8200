#pragma once
// The names under which the interaction laws are known to scene files (bonds.law,
// contacts.normal_law, ...), read from the law registry (registry.h), so a law added there is
// a valid name in a scene with nothing else to change. The scene schema validates law keys
// against these lists.
#include <string>
#include <vector>

namespace chipdem {

std::vector<std::string> bondLawNames();                // bonds.law
std::vector<std::string> normalContactLawNames();       // contacts.normal_law
std::vector<std::string> tangentialContactLawNames();   // contacts.tangential_law
std::vector<std::string> cohesiveContactLawNames();     // contacts.cohesive_law
std::vector<std::string> bondFailureRuleNames();        // bonds.<type>.failure_rule

}  // namespace chipdem
