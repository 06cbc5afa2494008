// Run configs in TOML (see launch/configs/ and docs/EVOLUTION.md): strict like
// scene files: an unknown table or key, a wrong type, a key that does not
// apply to the genome kind, or an invalid value stops the parse with
// "SOURCE:LINE:COLUMN: KEY: problem".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/file_text.hpp"
#include "evolution/config.hpp"

namespace springbok {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A config file that cannot be read at all: "path: cannot open the config file (reason)".
class ConfigFileError : public ConfigError, public UnopenedFile {
 public:
  ConfigFileError(const std::string& message, int error_number) : ConfigError(message), UnopenedFile(error_number) {}
};

// Parses a config; a body.scene path is read relative to base_dir. Starts
// from default_config(), so an absent key keeps its default. Throws ConfigError.
EvolutionConfig parse_config(std::string_view text, std::string_view source,
                             const std::filesystem::path& base_dir);

// Reads and parses a config file (scene paths relative to the file's folder).
EvolutionConfig load_config(const std::filesystem::path& path);

}  // namespace springbok
