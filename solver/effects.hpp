// The effects a scene can switch on. The contact kernel and the integrator
// are templates over an effect set: code for an effect that is off is not
// compiled into the instantiation a run uses (dispatch happens once per run).
#pragma once
#include <cstddef>
#include <string>
#include <utility>

namespace tinydem {

enum Effect : unsigned {
  kRotation = 1u << 0,  // torques, angular velocity, orientation
  kSliding = 1u << 1,   // tangential spring-dashpot with Coulomb limit
  kRolling = 1u << 2,   // rolling resistance (needs rotation)
  kTwisting = 1u << 3,  // twisting resistance (needs rotation)
  kDrag = 1u << 4,      // Stokes drag
  kMesh = 1u << 5,      // particle-mesh contacts
  kCohesion = 1u << 6,  // DMT adhesion while bodies overlap
};

// Every effect of a dry contact: what a scene without an effects list gets
// (less mesh, which the mesh itself switches on). Cohesion is on only when named.
constexpr unsigned kAllEffects = kRotation | kSliding | kRolling | kTwisting | kDrag | kMesh;
constexpr unsigned kEffectBits = kAllEffects | kCohesion;  // every bit there is
constexpr unsigned kEffectCount = 7;

// Rolling and twisting act through torques only: without rotation they are off.
constexpr unsigned canonical_effects(unsigned e) {
  e &= kEffectBits;
  if (!(e & kRotation)) e &= ~(kRolling | kTwisting);
  return e;
}

template <unsigned E>
struct Effects {
  static constexpr unsigned bits = E;
  static constexpr bool rotation = E & kRotation;
  static constexpr bool sliding = E & kSliding;
  static constexpr bool rolling = (E & kRolling) && rotation;
  static constexpr bool twisting = (E & kTwisting) && rotation;
  static constexpr bool drag = E & kDrag;
  static constexpr bool mesh = E & kMesh;
  static constexpr bool cohesion = E & kCohesion;
};

// The effects the contact law reads, and those the integrator reads. The
// law's and the integrator's code is instantiated for these alone
// (Effects<LawEffects<S>::bits>), so that effect sets that differ in drag
// or mesh share one law, and sets that differ in the law share one
// integrator: fewer copies to compile, the same code in each.
constexpr unsigned kLawEffects = kRotation | kSliding | kRolling | kTwisting | kCohesion;
constexpr unsigned kMotionEffects = kRotation | kDrag;
template <class EffectSet>
using LawEffects = Effects<EffectSet::bits & kLawEffects>;
template <class EffectSet>
using MotionEffects = Effects<EffectSet::bits & kMotionEffects>;

// body(Effects<e>{}) for the effect set e of a run: the call is dispatched
// once, at run time, to the instantiation of body for that set.
template <class Body, std::size_t... E>
auto with_effect_set(unsigned e, Body& body, std::index_sequence<E...>) {
  using Result = decltype(body(Effects<0>{}));
  using Call = Result (*)(Body&);
  static constexpr Call table[] = {[](Body& b) { return b(Effects<canonical_effects(E)>{}); }...};
  return table[canonical_effects(e)](body);
}
template <class Body>
auto with_effect_set(unsigned e, Body body) {
  return with_effect_set(e, body, std::make_index_sequence<kEffectBits + 1>{});
}

// "rotation", "sliding", ... -> bit; 0 for an unknown name.
unsigned effect_from_name(const std::string& name);
const char* effect_name(unsigned bit);
std::string effects_to_string(unsigned e);

}  // namespace tinydem
