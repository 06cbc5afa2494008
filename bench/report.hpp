// The standard report as text (what `springbok bench` prints) and as one JSON
// object (`springbok bench --json`, read by bench/plot_throughput.py and
// bench/report_markdown.py).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bench/standard_report.hpp"

namespace springbok::bench {

nlohmann::json to_json(const Report& report);
std::string to_text(const Report& report);

}  // namespace springbok::bench
