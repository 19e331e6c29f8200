#include "engine/laws/contact_laws.h"

#include <stdexcept>

namespace chipdem {
namespace {

template <class List>
int positionOrThrow(List list, const std::string& key, const std::string& name) {
  const int position = lawPositionOf(list, name);
  if (position >= 0) return position;
  std::string valid;
  for (const std::string& n : lawNamesOf(list)) valid += (valid.empty() ? "\"" : ", \"") + n + "\"";
  throw std::invalid_argument(key + " = \"" + name + "\" is not a contact law: one of " + valid);
}

}  // namespace

ContactLawChoice contactLawChoice(const std::string& normal, const std::string& tangential,
                                  const std::string& cohesive) {
  ContactLawChoice c;
  c.normal = positionOrThrow(NormalContactLaws{}, "contacts.normal_law", normal);
  c.tangential = positionOrThrow(TangentialContactLaws{}, "contacts.tangential_law", tangential);
  c.cohesive = positionOrThrow(CohesiveContactLaws{}, "contacts.cohesive_law", cohesive);
  return c;
}

}  // namespace chipdem
