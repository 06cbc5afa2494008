// Scene files: strict TOML describing a spring-mass system (see scenes/ and
// docs/SCENES.md). Every problem is reported with the key and the line it is on.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/model_spec.hpp"

namespace springbok {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scene {
  ModelSpec spec;
  std::string source;   // file name, or "<builtin walking cube>" for the embedded default
  std::string text;     // the TOML text as read
};

// Parses TOML text. Throws SceneError "source:line:column: key: problem" for an
// unknown key, a wrong type, a missing required key, a spring naming a missing
// mass, a zero-length spring, m <= 0, dt <= 0, and every other invalid value.
Scene parse_scene(std::string_view text, std::string_view source);

}  // namespace springbok
