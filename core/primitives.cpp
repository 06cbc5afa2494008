#include "core/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

namespace springbok {

namespace {

double distance(const Vec3& p, const Vec3& q) {
  const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::int32_t add_mass(ModelSpec& spec, const Vec3& position, double mass, const Vec3& velocity) {
  MassSpec m;
  m.mass = mass;
  m.position = position;
  m.velocity = velocity;
  spec.masses.push_back(m);
  return static_cast<std::int32_t>(spec.masses.size() - 1);
}

void add_spring(ModelSpec& spec, std::int32_t a, std::int32_t b, const SpringMaterial& mat) {
  spec.springs.push_back(spring_of(mat, a, b, distance(spec.masses[a].position, spec.masses[b].position)));
}

Appended begin(const ModelSpec& spec) {
  return {spec.masses.size(), 0, spec.springs.size(), 0};
}

Appended finish(Appended a, const ModelSpec& spec) {
  a.mass_count = spec.masses.size() - a.first_mass;
  a.spring_count = spec.springs.size() - a.first_spring;
  return a;
}

}  // namespace

Appended add_cube(ModelSpec& spec, const CubeParams& p) {
  LatticeParams l;
  l.center = p.center;
  l.cells = {1, 1, 1};
  l.cell_size = p.size;
  l.mass_per_node = p.mass / 8.0;
  l.velocity = p.velocity;
  l.material = p.material;
  return add_lattice(spec, l);
}

Appended add_lattice(ModelSpec& spec, const LatticeParams& p) {
  Appended out = begin(spec);
  const int nx = p.cells[0], ny = p.cells[1], nz = p.cells[2];
  const double h = p.cell_size;
  const Vec3 origin{p.center[0] - 0.5 * nx * h, p.center[1] - 0.5 * ny * h,
                    p.center[2] - 0.5 * nz * h};
  const auto node = [&](int i, int j, int k) {
    return static_cast<std::int32_t>(out.first_mass +
                                     (static_cast<std::size_t>(k) * (ny + 1) + j) * (nx + 1) + i);
  };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        add_mass(spec, {origin[0] + i * h, origin[1] + j * h, origin[2] + k * h},
                 p.mass_per_node, p.velocity);

  // Every pair of corners of every cell, each distinct pair once: edges and face
  // diagonals are shared by neighbouring cells, body diagonals belong to one cell.
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        std::int32_t corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = node(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
        for (int a = 0; a < 8; ++a)
          for (int b = a + 1; b < 8; ++b) {
            const std::int32_t lo = std::min(corner[a], corner[b]), hi = std::max(corner[a], corner[b]);
            if (seen.emplace(lo, hi).second) add_spring(spec, lo, hi, p.material);
          }
      }
  return finish(out, spec);
}

double lattice_masses(const std::array<int, 3>& cells) {
  return (cells[0] + 1.0) * (cells[1] + 1.0) * (cells[2] + 1.0);
}

double lattice_springs(const std::array<int, 3>& cells) {
  const double x = cells[0], y = cells[1], z = cells[2];
  const double edges = x * (y + 1) * (z + 1) + (x + 1) * y * (z + 1) + (x + 1) * (y + 1) * z;
  const double face_diagonals = 2 * (x * y * (z + 1) + x * (y + 1) * z + (x + 1) * y * z);
  return edges + face_diagonals + 4 * x * y * z;
}

Appended add_tetrahedron(ModelSpec& spec, const TetrahedronParams& p) {
  Appended out = begin(spec);
  const double a = p.size;
  // Regular tetrahedron with a horizontal base; centroid at the origin.
  const double r = a / std::sqrt(3.0);          // circumradius of the base triangle
  const double height = a * std::sqrt(2.0 / 3.0);
  const double base_z = -height / 4.0;           // centroid sits a quarter up
  const double pi = 3.14159265358979323846;
  for (int v = 0; v < 3; ++v) {
    const double angle = 2.0 * pi * v / 3.0;
    add_mass(spec, {p.center[0] + r * std::cos(angle), p.center[1] + r * std::sin(angle),
                    p.center[2] + base_z},
             p.mass / 4.0, p.velocity);
  }
  add_mass(spec, {p.center[0], p.center[1], p.center[2] + base_z + height}, p.mass / 4.0,
           p.velocity);
  const auto first = static_cast<std::int32_t>(out.first_mass);
  for (std::int32_t i = 0; i < 4; ++i)
    for (std::int32_t j = i + 1; j < 4; ++j) add_spring(spec, first + i, first + j, p.material);
  return finish(out, spec);
}

}  // namespace springbok
