#include "proto/codec.hpp"

#include <cstring>

namespace springbok::proto {

namespace {

constexpr char kMagic[4] = {'S', 'B', 'O', 'K'};

std::string sender(int rank) { return "rank " + std::to_string(rank); }

}  // namespace

const char* kind_name(MessageKind kind) {
  switch (kind) {
    case MessageKind::setup: return "setup";
    case MessageKind::ready: return "ready";
    case MessageKind::request: return "evaluation request";
    case MessageKind::result: return "evaluation result";
    case MessageKind::stop: return "stop";
    case MessageKind::failure: return "failure";
  }
  return "unknown";
}

std::vector<char> envelope(MessageKind kind) {
  std::vector<char> bytes(kEnvelopeBytes, 0);
  std::memcpy(bytes.data(), kMagic, 4);
  bytes[4] = static_cast<char>(kProtocolVersion & 0xff);   // little-endian, whatever the host
  bytes[5] = static_cast<char>(kProtocolVersion >> 8);
  bytes[6] = static_cast<char>(kind);
  return bytes;
}

MessageKind peek_kind(std::span<const char> bytes, int from_rank) {
  if (bytes.size() < kEnvelopeBytes)
    throw ProtocolError("message from " + sender(from_rank) + " is " + std::to_string(bytes.size()) +
                        " bytes long, shorter than the envelope: truncated or not springbok's");
  if (std::memcmp(bytes.data(), kMagic, 4) != 0)
    throw ProtocolError("message from " + sender(from_rank) + " does not start with springbok's magic bytes");
  const auto version = static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[4]) |
                                                  (static_cast<unsigned char>(bytes[5]) << 8));
  const auto kind = static_cast<MessageKind>(bytes[6]);
  const std::string named = std::string(kind_name(kind)) + " message from " + sender(from_rank);
  if (version != kProtocolVersion)
    throw ProtocolError(named + " is of protocol version " + std::to_string(version) + "; this build speaks " +
                        std::to_string(kProtocolVersion) + " (are all ranks the same springbok build?)");
  // reserved: a message re-encodes to its own bytes
  if (bytes[7] != 0)
    throw ProtocolError(named + " has reserved byte 7 of its envelope set to " +
                        std::to_string(static_cast<unsigned char>(bytes[7])) + ", not 0: not what this build writes");
  if (kind < MessageKind::setup || kind > MessageKind::failure)
    throw ProtocolError("message from " + sender(from_rank) + " is of unknown kind " +
                        std::to_string(static_cast<int>(bytes[6])));
  return kind;
}

void throw_undecodable(MessageKind kind, int from_rank, const std::string& what) {
  throw ProtocolError(std::string(kind_name(kind)) + " message from " + sender(from_rank) +
                      " cannot be decoded: " + what);
}

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace springbok::proto
