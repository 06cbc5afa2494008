// Scene files: strict TOML describing a spring-mass system (see scenes/ and
// docs/SCENES.md). Every problem is reported with the key and the line it is on.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_text.hpp"
#include "core/model_spec.hpp"

namespace springbok {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scene file that cannot be read at all (missing, a folder, no permission):
// "path: cannot open the scene file (reason)".
class SceneFileError : public SceneError, public UnopenedFile {
 public:
  SceneFileError(const std::string& message, int error_number) : SceneError(message), UnopenedFile(error_number) {}
};

// How a scene chose its time step and damping, kept apart from the spec so that
// a changed dt or integrator (springbok simulate's overrides) is resolved again.
struct TimeStepRule {
  bool automatic = false;                    // dt = "auto"
  double fraction = 0.5;                     // dt_fraction: dt = fraction * stability limit [-]
  bool allow_unstable = false;               // allow_unstable_dt: accept dt above the limit
  std::optional<double> damping_per_second;  // damping_per_second: per-step damping = rate^dt [-]
  std::string dt_origin;                     // "source:line:column: simulation.dt", or "--dt"
};

struct Scene {
  ModelSpec spec;
  std::string source;   // file name, or "<builtin walking cube>" for the embedded default
  std::string text;     // the TOML text as read
  TimeStepRule time_step;
  // set by resolve_time_step: omega_max at the initial state with the ground's
  // stiffness on every node and every cable taut [rad/s], and the integrator's limit 2/omega_max etc. [s]
  double omega_max = 0.0;
  double stability_limit = 0.0;
  std::vector<std::string> warnings;  // for the user, e.g. dt not checked for explicit Euler
};

struct SceneOptions {
  // false leaves dt = "auto", the dt check and damping_per_second to a later
  // resolve_time_step call (after overrides); until then spec.sim.dt is a placeholder
  bool resolve_time_step = true;
  // bytes the run may take (cli/memory_available.hpp); a scene that would need
  // more (core/primitives.hpp: simulation_bytes) is refused before it is built.
  // 0: not checked
  double memory_available = 0.0;
};

// Parses TOML text. Throws SceneError "source:line:column: key: problem" for an
// unknown key, a wrong type, a missing required key, a spring naming a missing
// mass, a zero-length spring, m <= 0, dt <= 0, and every other invalid value;
// and (unless deferred) a dt above the integrator's stability limit.
Scene parse_scene(std::string_view text, std::string_view source, const SceneOptions& options = {});

// Reads and parses the scene file at `path`; throws SceneFileError when it
// cannot be read, SceneError as parse_scene does.
Scene load_scene_file(const std::string& path, const SceneOptions& options = {});

// What a caller changes of a scene before its time step is resolved:
// `springbok simulate`'s --dt, --duration, --integrator and
// --allow-unstable-dt, and the same keywords of the Python module's simulate().
struct SceneOverrides {
  std::optional<double> dt, duration;  // [s]
  std::string integrator;              // empty: the scene's
  bool allow_unstable_dt = false;
};

// Applies them to the scene; a message names the override as `prefix` + its
// name ("--dt" on the command line, "dt" in Python). Throws SceneError.
void apply_overrides(Scene& scene, const SceneOverrides& overrides, std::string_view prefix);

// Applies scene.time_step to scene.spec: dt = "auto" becomes dt_fraction times
// the stability limit, an explicit dt above the limit is refused (SceneError
// naming dt, the limit and omega_max) unless allow_unstable_dt, and
// damping_per_second becomes the per-step damping at the final dt.
// omega_max is taken at the initial state with K_G on every node, whether it
// touches the ground yet or not, and every cable taut: contact and tension may
// start later, so this is conservative.
// Explicit Euler has no limit (0: it gains energy at every dt without damping):
// its explicit dt is accepted with a warning, and dt = "auto" is refused.
// Implicit Euler has none either (+inf): dt = "auto" takes dt_fraction of 2/omega_max,
// the symplectic schemes' limit, for comparable accuracy.
void resolve_time_step(Scene& scene);

}  // namespace springbok
