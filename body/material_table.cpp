#include "body/material_table.hpp"

#include <cmath>
#include <numbers>

namespace springbok {

namespace {

void push(MaterialTable& t, double k, double b, double c) {
  t.k.push_back(k);
  t.b.push_back(b);
  t.c.push_back(c);
}

}  // namespace

MaterialTable notes_materials() {
  MaterialTable t;
  push(t, 20000.0, 0.0, 0.0);                 // bone
  push(t, 1000.0, 0.0, 0.0);                  // tissue
  push(t, 5000.0, 0.25, 0.0);                 // muscle
  push(t, 5000.0, 0.25, std::numbers::pi);    // counter-phase muscle
  return t;
}

MaterialTable starting_table(std::size_t size, const MaterialRanges& r, Rng& rng) {
  const MaterialTable notes = notes_materials();
  MaterialTable t;
  for (std::size_t m = 0; m < size; ++m) {
    if (m < notes.size())
      push(t, reflect(notes.k[m], r.k), reflect(notes.b[m], r.b), wrap(notes.c[m], r.c));
    else
      push(t, uniform_real(rng, r.k.lo, r.k.hi), uniform_real(rng, r.b.lo, r.b.hi),
           uniform_real(rng, r.c.lo, r.c.hi));
  }
  return t;
}

std::string check_table(const MaterialTable& t, std::size_t size, const MaterialRanges& r) {
  if (t.k.size() != size || t.b.size() != size || t.c.size() != size)
    return "table: expected " + std::to_string(size) + " materials, got k " + std::to_string(t.k.size()) +
           ", b " + std::to_string(t.b.size()) + ", c " + std::to_string(t.c.size());
  for (std::size_t m = 0; m < size; ++m) {
    const std::string who = "table[" + std::to_string(m) + "]";
    if (!r.k.contains(t.k[m])) return out_of_range(who + ".k", t.k[m], r.k);
    if (!r.b.contains(t.b[m])) return out_of_range(who + ".b", t.b[m], r.b);
    if (!contains_periodic(r.c, t.c[m])) return out_of_periodic_range(who + ".c", t.c[m], r.c);
  }
  return {};
}

void mutate_table_gene(MaterialTable& t, std::size_t gene, const MaterialRanges& r, double sigma,
                       Rng& rng) {
  const std::size_t m = gene / 3;
  switch (gene % 3) {
    case 0: t.k[m] = gaussian_step(t.k[m], r.k, sigma, rng); break;
    case 1: t.b[m] = gaussian_step(t.b[m], r.b, sigma, rng); break;
    default: t.c[m] = gaussian_step_periodic(t.c[m], r.c, sigma, rng); break;
  }
}

MaterialTable crossover_tables(const MaterialTable& a, const MaterialTable& b, Rng& rng) {
  MaterialTable t = a;
  for (std::size_t m = 0; m < t.size(); ++m)
    if (bernoulli(rng, 0.5)) {
      t.k[m] = b.k[m];
      t.b[m] = b.b[m];
      t.c[m] = b.c[m];
    }
  return t;
}

}  // namespace springbok
