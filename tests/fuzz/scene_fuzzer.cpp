// Scene files (core/scene.hpp): any bytes give a scene whose model validates
// and builds, or a SceneError. What is accepted is written back as a scene
// (core/scene_writer.hpp) that reads back to the same spec, bit for bit.
#include <cstdint>
#include <string_view>

#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/scene_writer.hpp"
#include "fuzz_support.hpp"
#include "proto/codec.hpp"
#include "proto/serialize_types.hpp"

using namespace springbok;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    scene = parse_scene(text, "fuzz.toml");
  } catch (const SceneError&) {
    return 0;
  }
  fuzz::require(validate(scene.spec).empty(), "an accepted scene's spec validates");
  build_model(scene.spec);

  // the rewritten scene states the dt it resolved to, which need not be
  // stable: read it back without the dt check
  SceneOptions deferred;
  deferred.resolve_time_step = false;
  const Scene back = parse_scene(write_scene(scene.spec, "fuzz", "rewritten"), "rewritten.toml", deferred);
  fuzz::require(proto::portable_bytes(back.spec) == proto::portable_bytes(scene.spec),
                "a written scene reads back to the same spec");
  return 0;
}
