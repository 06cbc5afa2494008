// The messages between the master (rank 0) and the workers: what is asked,
// what comes back, and the control traffic around it. Wire types only: each
// has one cereal serialize with a class version, written with the portable
// binary archive by codec.hpp. A worker knows the run from the Setup message
// and then receives only genomes and their ids.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <cereal/cereal.hpp>

#include "body/evaluation_config.hpp"
#include "body/fitness.hpp"
#include "body/genome.hpp"
#include "body/genome_config.hpp"
#include "body/individual_id.hpp"
#include "proto/serialize_types.hpp"

namespace springbok::proto {

// Bumped whenever a message or a type inside one changes shape.
constexpr std::uint16_t kProtocolVersion = 7;

enum class MessageKind : std::uint8_t {
  setup = 1,     // master -> worker: how the run evaluates
  ready = 2,     // worker -> master: set up, with its thread count
  request = 3,   // master -> worker: genomes to evaluate
  result = 4,    // worker -> master: their fitness
  stop = 6,      // master -> worker: finish
  failure = 7,   // either way: a rank cannot go on, and why
};

const char* kind_name(MessageKind kind);

// The settings every evaluation of the run uses (no more of the run's config:
// a worker knows nothing of the GA), and the hash of the run's whole config
// (evolution/config_hash.hpp), which identifies the run in every request.
struct Setup {
  std::uint64_t config_hash = 0;
  EvaluationConfig evaluation;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

struct Ready {
  std::uint64_t config_hash = 0;   // of the Setup it answers
  std::int32_t threads = 1;        // OpenMP threads the worker evaluates with
  std::string host;
  std::string simd;                // the SIMD target it simulates on (core/simd_target.hpp)
  std::int64_t pid = 0;            // its process id on `host`

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

struct Candidate {
  IndividualId id = 0;
  Genome genome;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

// Several genomes in one message when evaluations are short.
struct EvaluationRequest {
  std::uint64_t config_hash = 0;   // must match the worker's Setup
  std::uint64_t request_id = 0;    // answered by the result with the same id
  GenomeKind kind = GenomeKind::gait;
  FitnessConfig fitness;           // settle and measured times of this evaluation
  std::vector<Candidate> candidates;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

enum class EvaluationStatus : std::uint8_t {
  ok = 0,         // a valid fitness
  invalid = 1,    // the robot diverged or cannot be built: an invalid individual
  error = 2,      // evaluating it threw on the worker; the master may retry elsewhere
};

struct CandidateResult {
  IndividualId id = 0;
  EvaluationStatus status = EvaluationStatus::ok;
  Fitness fitness;                 // valid only with status ok
  std::string cause;               // why invalid, or what threw
  std::uint64_t steps = 0;
  double thread_s = 0.0;           // thread-seconds spent on it (EvaluationCost)
  std::uint32_t lanes = 1;         // robots stepped side by side with it
  double lane_fill = 1.0;          // how full their lanes were

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

struct EvaluationResult {
  std::uint64_t request_id = 0;
  std::int32_t worker_rank = 0;
  double busy_s = 0.0;             // wall time the worker spent on the request
  std::vector<CandidateResult> results;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

struct Stop {
  std::string reason;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

struct Failure {
  std::int32_t rank = 0;
  std::string what;

  template <class Archive>
  void serialize(Archive& ar, std::uint32_t version);
};

}  // namespace springbok::proto

CEREAL_CLASS_VERSION(springbok::proto::Setup, 3);
CEREAL_CLASS_VERSION(springbok::proto::Ready, 3);
CEREAL_CLASS_VERSION(springbok::proto::Candidate, 1);
CEREAL_CLASS_VERSION(springbok::proto::EvaluationRequest, 1);
CEREAL_CLASS_VERSION(springbok::proto::CandidateResult, 2);
CEREAL_CLASS_VERSION(springbok::proto::EvaluationResult, 1);
CEREAL_CLASS_VERSION(springbok::proto::Stop, 1);
CEREAL_CLASS_VERSION(springbok::proto::Failure, 1);

#include "proto/messages_serialize.hpp"
