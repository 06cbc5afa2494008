#include "cli/run_file_arguments.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/file_format.hpp"
#include "io/run_history.hpp"

namespace springbok {

std::vector<std::string> run_files_among(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  const auto given = [&](const std::string& history) {
    return std::any_of(paths.begin(), paths.end(), [&](const std::string& p) {
      std::error_code ignored;
      return history_file_of(p) != p && fs::equivalent(history_file_of(p), history, ignored);
    });
  };
  std::vector<std::string> runs;
  for (const std::string& p : paths) {
    if (hdf5_file_format(p) != kRunHistoryFormat) {
      runs.push_back(p);
      continue;
    }
    if (!given(p)) {
      std::string run = p;
      if (const auto at = run.rfind(".history.h5"); at != std::string::npos) run.replace(at, 11, ".h5");
      throw std::invalid_argument(p + " is a run's history: give its run file (" + run + ")");
    }
  }
  return runs;
}

}  // namespace springbok
