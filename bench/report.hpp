// The standard report as text (the table `springbok bench` prints) and as one
// JSON object (`springbok bench --json`, read by bench/plot_throughput.py).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bench/throughput.hpp"

namespace springbok::bench {

nlohmann::json to_json(const Report& report);
std::string to_text(const Report& report);

}  // namespace springbok::bench
