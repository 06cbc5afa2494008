// How the GA's types are written to a cereal archive, as the bodies' are in
// proto/serialize_types.hpp: one function per type, every field, in
// declaration order. The run file's checkpoints, its migrant files and the
// run's config hash are made of these. A field added to one of these structs
// must be added here, or a resumed run silently gets its default; the
// round-trip tests in tests/proto and tests/io compare every field.
#pragma once

#include "evolution/archipelago.hpp"
#include "evolution/config.hpp"
#include "evolution/individual.hpp"
#include "proto/serialize_types.hpp"

namespace springbok {

// --- individuals ---

template <class Archive>
void serialize(Archive& ar, Individual& i) {
  ar(i.id, i.parents, i.genome, i.fitness, i.age);
}

template <class Archive>
void serialize(Archive& ar, Island& i) {
  ar(i.index, i.population);
}

// --- the run config ---

template <class Archive>
void serialize(Archive& ar, RunConfig& r) {
  ar(r.seed, r.generations, r.max_evaluations, r.islands, r.population, r.threads);
}

template <class Archive>
void serialize(Archive& ar, WorkersConfig& w) {
  ar(w.hang_after, w.hang_floor);
}

template <class Archive>
void serialize(Archive& ar, AlgorithmConfig& a) {
  ar(a.name, a.tournament, a.elitism, a.crossover_rate, a.mutation_rate, a.survival);
}

template <class Archive>
void serialize(Archive& ar, MigrationConfig& m) {
  ar(m.every, m.migrants, m.topology, m.emigrants, m.replace);
}

template <class Archive>
void serialize(Archive& ar, EvolutionConfig& c) {
  ar(c.run, c.workers, c.algorithm, c.migration, c.fitness, c.physics, c.genome, c.body);
}

// --- what the run file keeps of a run ---

template <class Archive>
void serialize(Archive& ar, ArchipelagoState& s) {
  ar(s.islands, s.champion, s.has_champion, s.generation, s.evaluations, s.invalid);
}

}  // namespace springbok
