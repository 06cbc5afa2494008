// The messages' serialize bodies (included by messages.hpp). Each checks its
// class version: a message from a different protocol is refused by name, not
// misread.
#pragma once

#include <string>

#include "proto/version_error.hpp"

namespace springbok::proto {

template <class Archive>
void Setup::serialize(Archive& ar, std::uint32_t version) {
  require_version("Setup", version, 3);
  ar(config_hash, evaluation);
}

template <class Archive>
void Ready::serialize(Archive& ar, std::uint32_t version) {
  require_version("Ready", version, 3);
  ar(config_hash, threads, host, simd, pid);
}

template <class Archive>
void Candidate::serialize(Archive& ar, std::uint32_t version) {
  require_version("Candidate", version, 1);
  ar(id, genome);
}

template <class Archive>
void EvaluationRequest::serialize(Archive& ar, std::uint32_t version) {
  require_version("EvaluationRequest", version, 1);
  ar(config_hash, request_id, kind, fitness, candidates);
}

template <class Archive>
void CandidateResult::serialize(Archive& ar, std::uint32_t version) {
  require_version("CandidateResult", version, 2);
  ar(id, status, fitness, cause, steps, thread_s, lanes, lane_fill);
}

template <class Archive>
void EvaluationResult::serialize(Archive& ar, std::uint32_t version) {
  require_version("EvaluationResult", version, 1);
  ar(request_id, worker_rank, busy_s, results);
}

template <class Archive>
void Stop::serialize(Archive& ar, std::uint32_t version) {
  require_version("Stop", version, 1);
  ar(reason);
}

template <class Archive>
void Failure::serialize(Archive& ar, std::uint32_t version) {
  require_version("Failure", version, 1);
  ar(rank, what);
}

}  // namespace springbok::proto
