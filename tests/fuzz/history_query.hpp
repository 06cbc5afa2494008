// The run_history target's input: a history file followed by a fixed-size
// trailer saying what to ask of it (the run, islands and rows a run file's
// checkpoint would name, and an evaluation to find). write_seeds.cpp writes
// seeds this way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "io/run_history.hpp"

namespace springbok::fuzz {

struct HistoryQuery {
  std::uint64_t run_id = 0;
  IndividualId id = 0;           // the evaluation to find
  IslandRange islands{0, 1};
  HistoryLength length;
};

constexpr std::size_t kQueryBytes = 28;

namespace query_detail {
template <class T>
T little(const std::uint8_t* at) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(static_cast<T>(at[i]) << (8 * i));
  return v;
}
template <class T>
void put(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out += static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff);
}
}  // namespace query_detail

// from the last kQueryBytes bytes of an input: islands 1 to 8; rows below 2^16,
// as a run file's checkpoint of a small run would name
inline HistoryQuery read_query(const std::uint8_t* q) {
  using query_detail::little;
  HistoryQuery h;
  h.run_id = little<std::uint64_t>(q);
  h.id = little<std::uint64_t>(q + 8);
  h.length.generations = little<std::uint16_t>(q + 16);
  h.length.migrations = little<std::uint16_t>(q + 18);
  h.length.evaluations = little<std::uint16_t>(q + 20);
  h.length.genome_bytes = little<std::uint16_t>(q + 22);
  h.length.cause_bytes = little<std::uint16_t>(q + 24);
  h.islands.first = q[26];
  h.islands.end = h.islands.first + 1 + q[27] % 8;
  return h;
}

inline std::string query_bytes(const HistoryQuery& h) {
  using query_detail::put;
  std::string out;
  put(out, h.run_id);
  put(out, h.id);
  put(out, static_cast<std::uint16_t>(h.length.generations));
  put(out, static_cast<std::uint16_t>(h.length.migrations));
  put(out, static_cast<std::uint16_t>(h.length.evaluations));
  put(out, static_cast<std::uint16_t>(h.length.genome_bytes));
  put(out, static_cast<std::uint16_t>(h.length.cause_bytes));
  put(out, static_cast<std::uint8_t>(h.islands.first));
  put(out, static_cast<std::uint8_t>(h.islands.size() - 1));
  return out;
}

}  // namespace springbok::fuzz
