#pragma once
// The contact laws the engine knows, part by part: the one place where a law is added (its
// own header beside these, its #include and one entry in its list below). The registry (registry.cpp), the scene's
// allowed names (contacts.normal_law, ...) and `chipdem run --list-models` read these lists. A
// run picks one law of each list by name, once (World::contact_law), and withContactLaw calls
// the loop compiled for that composition (ComposedContactLaw).
#include <string>

#include "engine/laws/composed_contact_law.h"
#include "engine/laws/hertz_normal.h"
#include "engine/laws/incremental_coulomb_tangential.h"
#include "engine/laws/law_list.h"
#include "engine/laws/linear_dashpot_normal.h"
#include "engine/laws/no_cohesion.h"

namespace chipdem {

// The first law of each list is the default.
using NormalContactLaws = LawList<LinearDashpotNormal, HertzNormal>;
using TangentialContactLaws = LawList<IncrementalCoulombTangential>;
using CohesiveContactLaws = LawList<NoCohesion>;

// A run's contact law: the position of each part in its list.
struct ContactLawChoice {
  int normal = 0, tangential = 0, cohesive = 0;
};

// The choice for the scene's names; throws std::invalid_argument for a name not listed (the
// scene schema rejects those first, with their file and line).
ContactLawChoice contactLawChoice(const std::string& normal, const std::string& tangential,
                                  const std::string& cohesive);

// fn(ComposedContactLaw<...>{}) for the chosen parts: one instantiation of fn per composition.
template <class Fn>
auto withContactLaw(const ContactLawChoice& choice, Fn&& fn) {
  return withLawAt(NormalContactLaws{}, choice.normal, [&](auto normal) {
    return withLawAt(TangentialContactLaws{}, choice.tangential, [&](auto tangential) {
      return withLawAt(CohesiveContactLaws{}, choice.cohesive, [&](auto cohesive) {
        return fn(ComposedContactLaw<decltype(normal), decltype(tangential), decltype(cohesive)>{});
      });
    });
  });
}

}  // namespace chipdem
