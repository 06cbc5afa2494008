// How the simulation's and the bodies' types are written to a cereal archive:
// one function per type, every field, in declaration order. The messages
// (messages.hpp) are made of these, and so are the GA's types
// (evolution/serialize.hpp) in the run file's checkpoint. A field
// added to one of these structs must be added here, or it silently keeps its
// default on the other side; the round-trip tests in tests/proto compare
// every field.
#pragma once

#include <cereal/cereal.hpp>
#include <cereal/types/array.hpp>
#include <cereal/types/optional.hpp>
#include <cereal/types/string.hpp>
#include <cereal/types/variant.hpp>
#include <cereal/types/vector.hpp>

#include "body/evaluation_config.hpp"
#include "body/fitness.hpp"
#include "body/genome.hpp"
#include "body/genome_fields.hpp"
#include "body/genome_config.hpp"
#include "core/model_spec.hpp"

namespace springbok {

// --- simulation ---

template <class Archive>
void serialize(Archive& ar, SimulationParams& p) {
  ar(p.dt, p.duration, p.integrator, p.gravity, p.damping, p.drag, p.omega, p.breathing_ramp);
}

template <class Archive>
void serialize(Archive& ar, GroundParams& g) {
  ar(g.enabled, g.stiffness, g.mu_s, g.mu_k, g.normal);
}

template <class Archive>
void serialize(Archive& ar, MassSpec& m) {
  ar(m.mass, m.position, m.velocity, m.fixed, m.locked_axes);
}

template <class Archive>
void serialize(Archive& ar, SpringSpec& s) {
  ar(s.a, s.b);
#define SPRINGBOK_SERIALIZE_FIELD(type, member, key, fallback, bound, material, need, what) ar(s.member);
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_SERIALIZE_FIELD)
#undef SPRINGBOK_SERIALIZE_FIELD
}

template <class Archive>
void serialize(Archive& ar, ModelSpec& m) {
  ar(m.sim, m.ground, m.masses, m.springs);
}

// --- genomes and their fitness ---

template <class Archive>
void serialize(Archive& ar, MaterialTable& t) {
  ar(t.k, t.b, t.c);
}

// a genome's fields in body/genome_fields.hpp's order, the material table's
// columns flattened (the same bytes as the table written whole)
template <class Archive, class G>
  requires requires(G& g) { genome_fields(g, [](const char*, auto&) {}); }
void serialize(Archive& ar, G& g) {
  genome_fields(g, [&ar](const char*, auto& member) { ar(member); });
}

template <class Archive>
void serialize(Archive& ar, Fitness& f) {
  ar(f.valid, f.value, f.distance, f.body_length, f.cause);
}

// --- what evaluating them takes ---

template <class Archive>
void serialize(Archive& ar, Range& r) {
  ar(r.lo, r.hi);
}

template <class Archive>
void serialize(Archive& ar, FitnessConfig& f) {
  ar(f.settle, f.duration, f.per_body_length, f.robust, f.noise_draws, f.robust_rule);
}

template <class Archive>
void serialize(Archive& ar, PhysicsConfig& p) {
  ar(p.sim, p.ground);
}

template <class Archive>
void serialize(Archive& ar, GenomeConfig& g) {
  ar(g.kind, g.k, g.b, g.c, g.omega, g.sigma, g.materials, g.evolve_table, g.encoding, g.grid, g.fill,
     g.min_spheres, g.max_spheres, g.radius, g.weight, g.hidden_nodes, g.damping_ratio);
}

template <class Archive>
void serialize(Archive& ar, BodyConfig& b) {
  ar(b.scene, b.scene_body, b.cells, b.cell_size, b.mass_per_node);
}

template <class Archive>
void serialize(Archive& ar, EvaluationConfig& e) {
  ar(e.genome, e.body, e.physics, e.fitness, e.threads);
}

}  // namespace springbok
