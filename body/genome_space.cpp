#include "body/genome_space.hpp"

#include "body/cppn_space.hpp"
#include "body/gait_space.hpp"
#include "body/material_space.hpp"
#include "body/sphere_space.hpp"
#include "body/voxel_space.hpp"
#include "core/primitives.hpp"

namespace springbok {

namespace {

// the gait's body: the scene's masses and springs, or a block of cells resting
// on the ground, centred on x = y = 0
ModelSpec gait_body(const BodyConfig& body) {
  if (!body.scene.empty()) return body.scene_body;
  ModelSpec spec;
  LatticeParams p;
  p.cells = body.cells;
  p.cell_size = body.cell_size;
  p.mass_per_node = body.mass_per_node;
  p.center = {0.0, 0.0, 0.5 * body.cells[2] * body.cell_size};
  add_lattice(spec, p);
  return spec;
}

}  // namespace

std::unique_ptr<GenomeSpace> make_genome_space(const GenomeConfig& genome, const BodyConfig& body,
                                               const PhysicsConfig& physics) {
  switch (genome.kind) {
    case GenomeKind::gait: return std::make_unique<GaitSpace>(gait_body(body), genome, physics);
    case GenomeKind::materials: return std::make_unique<MaterialSpace>(genome, body, physics);
    case GenomeKind::morphology:
      switch (genome.encoding) {
        case MorphologyEncoding::direct: return std::make_unique<VoxelSpace>(genome, body, physics);
        case MorphologyEncoding::spheres: return std::make_unique<SphereSpace>(genome, body, physics);
        case MorphologyEncoding::cppn: return std::make_unique<CppnSpace>(genome, body, physics);
      }
  }
  return nullptr;
}

}  // namespace springbok
