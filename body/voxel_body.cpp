#include "body/voxel_body.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/damping.hpp"

namespace springbok {

std::uint64_t grid_site_space(const VoxelGrid& grid) {
  // the corner lattice's dimensions, each below 2^20, and never 0
  std::uint64_t space = 1;
  for (const int n : grid.dims) space = (space << 20) | static_cast<std::uint64_t>(n + 1);
  return space;
}

std::size_t VoxelGrid::occupied() const {
  return static_cast<std::size_t>(std::count_if(cells.begin(), cells.end(), [](std::int32_t c) { return c != 0; }));
}

VoxelGrid largest_component(const VoxelGrid& grid) {
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  std::vector<int> label(grid.cells.size(), -1);
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> stack;
  // flood fill from each unlabelled occupied cell, in cell order
  for (std::size_t start = 0; start < grid.cells.size(); ++start) {
    if (grid.cells[start] == 0 || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    std::size_t size = 0;
    label[start] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++size;
      const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % ny),
                k = static_cast<int>(c / (static_cast<std::size_t>(nx) * ny));
      const int neighbours[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                    {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= ny || n[2] < 0 || n[2] >= nz) continue;
        const std::size_t d = grid.index(n[0], n[1], n[2]);
        if (grid.cells[d] == 0 || label[d] >= 0) continue;
        label[d] = id;
        stack.push_back(d);
      }
    }
    sizes.push_back(size);
  }
  VoxelGrid out = grid;
  if (sizes.empty()) return out;
  // the first of the largest: components are numbered by their lowest cell
  const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t c = 0; c < out.cells.size(); ++c)
    if (label[c] != keep) out.cells[c] = 0;
  return out;
}

SpringMaterial shared_material(std::span<const std::int32_t> materials, const MaterialTable& t) {
  SpringMaterial s;
  const bool one = std::all_of(materials.begin(), materials.end(),
                               [&](std::int32_t m) { return m == materials.front(); });
  if (one) {
    const auto m = static_cast<std::size_t>(materials.front());
    s.k = t.k[m];
    s.amplitude = t.b[m];
    s.phase = t.c[m];
    return s;
  }
  double k = 0.0, a = 0.0, b = 0.0;
  for (const std::int32_t mi : materials) {
    const auto m = static_cast<std::size_t>(mi);
    k += t.k[m];
    a += t.b[m] * std::cos(t.c[m]);
    b += t.b[m] * std::sin(t.c[m]);
  }
  const double n = static_cast<double>(materials.size());
  s.k = k / n;
  a /= n;
  b /= n;
  s.amplitude = std::hypot(a, b);
  s.phase = s.amplitude > 0.0 ? std::atan2(b, a) : 0.0;
  return s;
}

Appended add_voxels(ModelSpec& spec, const VoxelGrid& grid, const MaterialTable& table,
                    const VoxelBodyParams& p) {
  Appended out{spec.masses.size(), 0, spec.springs.size(), 0};
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const auto corner = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * (ny + 1) + j) * (nx + 1) + i;
  };

  // the occupied cells' bounding box places the body
  int lo[3] = {nx, ny, nz}, hi[3] = {-1, -1, -1};
  std::vector<bool> used((nx + 1) * (ny + 1) * (nz + 1), false);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (grid.cells[grid.index(i, j, k)] == 0) continue;
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], ijk[a]);
          hi[a] = std::max(hi[a], ijk[a] + 1);
        }
        for (int c = 0; c < 8; ++c) used[corner(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] = true;
      }
  if (hi[0] < 0) return out;  // no occupied cell

  const double h = p.cell_size;
  const double x0 = 0.5 * (lo[0] + hi[0]) * h, y0 = 0.5 * (lo[1] + hi[1]) * h, z0 = lo[2] * h;
  // a whole body names its nodes by their corners of the grid, so that bodies
  // cut from one grid can share lanes (core/lane_group.hpp)
  const bool whole_body = spec.masses.empty();
  if (whole_body) spec.site_space = grid_site_space(grid);
  std::vector<std::int32_t> node(used.size(), -1);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        if (!used[corner(i, j, k)]) continue;
        node[corner(i, j, k)] = static_cast<std::int32_t>(spec.masses.size());
        MassSpec m;
        m.mass = p.mass_per_node;
        m.position = {i * h - x0, j * h - y0, k * h - z0};
        if (whole_body) m.site = static_cast<std::int64_t>(corner(i, j, k));
        spec.masses.push_back(m);
      }

  // springs in order of first appearance; each remembers the cells that share it
  // (an edge up to 4, a face diagonal up to 2, a body diagonal 1)
  struct Shared {
    std::int32_t a, b;
    std::array<std::int32_t, 4> materials;
    std::size_t count;
  };
  std::vector<Shared> springs;
  std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> where;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::int32_t cell = grid.cells[grid.index(i, j, k)];
        if (cell == 0) continue;
        std::int32_t corners[8];
        for (int c = 0; c < 8; ++c) corners[c] = node[corner(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))];
        for (int a = 0; a < 8; ++a)
          for (int b = a + 1; b < 8; ++b) {
            const auto key = std::minmax(corners[a], corners[b]);
            const auto [it, fresh] = where.emplace(key, springs.size());
            if (fresh) springs.push_back({key.first, key.second, {}, 0});
            Shared& s = springs[it->second];
            s.materials[s.count++] = cell - 1;
          }
      }

  for (const Shared& s : springs) {
    const SpringMaterial mat = shared_material(std::span(s.materials.data(), s.count), table);
    const Vec3& pa = spec.masses[s.a].position;
    const Vec3& pb = spec.masses[s.b].position;
    SpringSpec spring;
    spring.a = s.a;
    spring.b = s.b;
    spring.k = mat.k;
    spring.rest = std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                            (pb[2] - pa[2]) * (pb[2] - pa[2]));
    spring.amplitude = mat.amplitude;
    spring.phase = mat.phase;
    spring.dashpot = dashpot_for_damping_ratio(p.damping_ratio, mat.k, 0.5 * p.mass_per_node);
    spec.springs.push_back(spring);
  }
  out.mass_count = spec.masses.size() - out.first_mass;
  out.spring_count = spec.springs.size() - out.first_spring;
  return out;
}

}  // namespace springbok
