// The time now as the files record it: ISO 8601 in UTC, to the second
// ("2026-12-25T04:40:32Z").
#pragma once

#include <ctime>
#include <string>

namespace springbok {

inline std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace springbok
