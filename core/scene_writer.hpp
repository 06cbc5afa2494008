// Writes a ModelSpec as a scene file that parse_scene reads back to the same
// spec, bit for bit: every mass and spring explicit, every number with enough
// digits to round-trip. Used to save an evolved robot as a scene.
#pragma once

#include <string>
#include <string_view>

#include "core/model_spec.hpp"

namespace springbok {

std::string write_scene(const ModelSpec& spec, std::string_view name, std::string_view description);

}  // namespace springbok
