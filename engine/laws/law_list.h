#pragma once
// A compile-time list of law types, and the call of a generic function with the one at a
// position known only at run time: how a name in a scene selects a compiled loop.
#include <string>
#include <vector>

namespace chipdem {

template <class... Laws>
struct LawList {
  static constexpr int size = sizeof...(Laws);
};

template <class... Laws>
std::vector<std::string> lawNamesOf(LawList<Laws...>) {
  return {Laws::name...};
}

// The position of the law called `name` in the list, or -1.
template <class... Laws>
int lawPositionOf(LawList<Laws...> list, const std::string& name) {
  const std::vector<std::string> names = lawNamesOf(list);
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

// fn(Law{}) for the law at `position` (the last one for any position past it).
template <class First, class... Rest, class Fn>
auto withLawAt(LawList<First, Rest...>, int position, Fn&& fn) {
  if constexpr (sizeof...(Rest) == 0) {
    return fn(First{});
  } else {
    if (position <= 0) return fn(First{});
    return withLawAt(LawList<Rest...>{}, position - 1, fn);
  }
}

}  // namespace chipdem
