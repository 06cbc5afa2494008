// Every per-spring attribute, declared once. Two lists:
//  - SPRINGBOK_SPRING_FIELDS: what a scene says of a spring besides its ends.
//    SpringSpec's members, the [[spring]] keys the scene reader takes and the
//    writer writes, the wire format (proto/) and, for the rows marked
//    `material`, what a [[cube]] or [[lattice]] gives all its springs
//    (SpringMaterial) are generated from it.
//  - SPRINGBOK_SPRING_PARAMETERS: the doubles the force kernel reads per
//    spring, derived from the fields by kernel_parameters(). The model's
//    arrays (in spring and in slot order), the lane views and the lane
//    groups' side-by-side copies are generated from it.
// A new per-spring force adds a field, a parameter and its line in
// kernel_parameters(); the rest follows (docs/ARCHITECTURE.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace springbok {

// X(type, member, scene key, default, bound, material, need, unit and meaning)
//  bound:    the check a scene file's value gets (core/scene.cpp's Bound)
//  material: true when a primitive's material gives it to every spring
//  need:     required in a [[spring]] table, or optional
#define SPRINGBOK_SPRING_FIELDS(X)                                                          \
  X(double, k, "k", 10000.0, positive, true, required, "stiffness [N/m]")                   \
  X(double, rest, "rest", 0.0, positive, false, optional, "L0_init [m]; default: the ends' distance") \
  X(double, amplitude, "b", 0.0, amplitude, true, optional, "breathing b (relative) [-]")   \
  X(double, phase, "c", 0.0, any, true, optional, "breathing c [rad]")                      \
  X(bool, cable, "cable", false, any, false, optional, "tension only")                     \
  X(double, dashpot, "dashpot", 0.0, non_negative, true, optional, "Kelvin-Voigt dashpot c [N s/m]")

// Expands `declaration` only for the fields whose material column is true.
#define SPRINGBOK_IF_MATERIAL_true(declaration) declaration
#define SPRINGBOK_IF_MATERIAL_false(declaration)

struct SpringSpec {
  std::int32_t a = 0, b = 0;  // mass indices
#define SPRINGBOK_SPEC_MEMBER(type, member, key, fallback, bound, material, need, what) type member = fallback;
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_SPEC_MEMBER)
#undef SPRINGBOK_SPEC_MEMBER
};

// What a primitive's springs are made of: the material rows of the fields.
struct SpringMaterial {
#define SPRINGBOK_MATERIAL_MEMBER(type, member, key, fallback, bound, material, need, what) \
  SPRINGBOK_IF_MATERIAL_##material(type member = fallback;)
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_MATERIAL_MEMBER)
#undef SPRINGBOK_MATERIAL_MEMBER
};

// A spring made of `made_of` between masses a and b, at rest at length `rest`.
inline SpringSpec spring_of(const SpringMaterial& made_of, std::int32_t a, std::int32_t b, double rest) {
  SpringSpec s;
  s.a = a;
  s.b = b;
  s.rest = rest;
#define SPRINGBOK_COPY_MATERIAL(type, member, key, fallback, bound, material, need, what) \
  SPRINGBOK_IF_MATERIAL_##material(s.member = made_of.member;)
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_COPY_MATERIAL)
#undef SPRINGBOK_COPY_MATERIAL
  return s;
}

// X(member, unit and meaning)
#define SPRINGBOK_SPRING_PARAMETERS(X)                                                   \
  X(k, "stiffness [N/m]")                                                                \
  X(rest, "L0_init [m]")                                                                 \
  X(rest_sin, "L0_init b cos c, the breathing's sin(wt) part [m]")                      \
  X(rest_cos, "L0_init b sin c, the breathing's cos(wt) part [m]")                      \
  X(cable, "1 for a tension-only spring, else 0 [-]")                                   \
  X(dashpot, "dashpot c: the axial force gains c dL/dt [N s/m]")

// One value (T = double), one array (std::vector<double>) or one pointer
// (const double*) per kernel parameter.
template <class T>
struct SpringParameters {
#define SPRINGBOK_PARAMETER_MEMBER(member, what) T member{};
  SPRINGBOK_SPRING_PARAMETERS(SPRINGBOK_PARAMETER_MEMBER)
#undef SPRINGBOK_PARAMETER_MEMBER
};

// Calls f(p.member...) for each parameter, on the same member of every p.
template <class F, class... P>
void for_each_parameter(F&& f, P&&... p) {
#define SPRINGBOK_VISIT_PARAMETER(member, what) f(p.member...);
  SPRINGBOK_SPRING_PARAMETERS(SPRINGBOK_VISIT_PARAMETER)
#undef SPRINGBOK_VISIT_PARAMETER
}

// What the kernel reads of spring s. L0(t) = rest + rest_sin sin(wt) +
// rest_cos cos(wt), as sin(wt + c) = sin(wt) cos(c) + cos(wt) sin(c): one sin
// and one cos per step instead of one per spring.
inline SpringParameters<double> kernel_parameters(const SpringSpec& s) {
  SpringParameters<double> p;
  p.k = s.k;
  p.rest = s.rest;
  p.rest_sin = s.rest * s.amplitude * std::cos(s.phase);
  p.rest_cos = s.rest * s.amplitude * std::sin(s.phase);
  p.cable = s.cable ? 1.0 : 0.0;
  p.dashpot = s.dashpot;
  return p;
}

// A lane that holds no spring: an always slack cable (L <= infinity) of no
// stiffness, whose force is exactly zero whatever its ends do.
inline SpringParameters<double> absent_spring() {
  SpringParameters<double> p;
  p.rest = std::numeric_limits<double>::infinity();
  p.cable = 1.0;
  return p;
}

}  // namespace springbok
