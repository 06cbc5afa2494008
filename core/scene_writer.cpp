#include "core/scene_writer.hpp"

#include <cstdio>
#include <string>
#include <string_view>

#include "core/step.hpp"

namespace springbok {

namespace {

// %.17g round-trips every double; TOML needs a decimal point or an exponent to
// read it back as a float, not an integer
std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string s = buffer;
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

// a field of core/spring_attributes.hpp as its TOML value
std::string value(double v) { return number(v); }
std::string value(bool v) { return v ? "true" : "false"; }

std::string vec3(const Vec3& v) {
  std::string out = "[";
  out += number(v[0]);
  out += ", ";
  out += number(v[1]);
  out += ", ";
  out += number(v[2]);
  out += "]";
  return out;
}

// TOML basic string: quotes, backslashes and control characters escaped
std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void write_masses(const ModelSpec& spec, std::string& out) {
  static constexpr const char* axes[3] = {"\"x\"", "\"y\"", "\"z\""};
  for (const MassSpec& m : spec.masses) {
    out += "\n[[mass]]\nposition = " + vec3(m.position) + "\nmass = " + number(m.mass) + "\n";
    if (m.velocity != Vec3{0.0, 0.0, 0.0}) out += "velocity = " + vec3(m.velocity) + "\n";
    if (m.fixed) out += "fixed = true\n";
    std::string locked;
    for (int a = 0; a < 3; ++a) {
      if (!m.locked_axes[a]) continue;
      if (!locked.empty()) locked += ", ";
      locked += axes[a];
    }
    if (!locked.empty()) out += "locked = [" + locked + "]\n";
  }
}

void write_springs(const ModelSpec& spec, std::string& out) {
  for (const SpringSpec& s : spec.springs) {
    out += "\n[[spring]]\nends = [" + std::to_string(s.a) + ", " + std::to_string(s.b) + "]\n";
    // each field the reader needs, or that differs from its default
#define SPRINGBOK_WRITE_FIELD(type, member, key, fallback, bound, material, need, what) \
  if (std::string_view(#need) == "required" || s.member != fallback) out += key " = " + value(s.member) + "\n";
    SPRINGBOK_SPRING_FIELDS(SPRINGBOK_WRITE_FIELD)
#undef SPRINGBOK_WRITE_FIELD
  }
}

}  // namespace

std::string write_scene(const ModelSpec& spec, std::string_view name, std::string_view description) {
  const SimulationParams& sim = spec.sim;
  std::string out;
  out += "[meta]\nname = " + quoted(name) + "\ndescription = " + quoted(description) + "\n";
  out += "\n[simulation]\ndt = " + number(sim.dt) + "\nduration = " + number(sim.duration) +
         "\nintegrator = \"" + std::string(integrator_name(sim.integrator)) + "\"\ngravity = " +
         vec3(sim.gravity) + "\ndamping = " + number(sim.damping) + "\ndrag = " + number(sim.drag) +
         "\nomega = " + number(sim.omega) + "\nbreathing_ramp = " + number(sim.breathing_ramp) + "\n";
  if (spec.ground.enabled) {
    const GroundParams& g = spec.ground;
    out += "\n[ground]\nstiffness = " + number(g.stiffness) + "\nmu_s = " + number(g.mu_s) +
           "\nmu_k = " + number(g.mu_k) + "\nnormal = \"" +
           (g.normal == FrictionNormal::applied ? "applied" : "reaction") + "\"\n";
  }
  write_masses(spec, out);
  write_springs(spec, out);
  return out;
}

}  // namespace springbok
