// What `springbok simulate` prints about a run: one JSON object, or a few lines
// for a person.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace springbok {

struct Model;
struct RunResult;

struct RunContext {
  std::string scene_source;
};

nlohmann::json summary_json(const Model& model, const RunResult& result, const RunContext& context);
std::string summary_text(const Model& model, const RunResult& result, const RunContext& context);

}  // namespace springbok
