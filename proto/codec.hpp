// Messages as bytes: an 8-byte envelope (magic, protocol version, kind) and
// the message in cereal's portable binary archive (fixed widths, one byte
// order), so ranks on different machines read each other. decode() refuses a
// foreign, truncated, over-long or other-version message with a ProtocolError
// that names the sending rank and the message kind. Bytes are read through
// CheckedInputArchive, which refuses lengths past their end and booleans other
// than 0 or 1.
#pragma once

#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <cereal/archives/portable_binary.hpp>

#include "proto/checked_input_archive.hpp"
#include "proto/messages.hpp"
#include "proto/version_error.hpp"

namespace springbok::proto {

template <class T>
constexpr MessageKind kind_of();
template <> constexpr MessageKind kind_of<Setup>() { return MessageKind::setup; }
template <> constexpr MessageKind kind_of<Ready>() { return MessageKind::ready; }
template <> constexpr MessageKind kind_of<EvaluationRequest>() { return MessageKind::request; }
template <> constexpr MessageKind kind_of<EvaluationResult>() { return MessageKind::result; }
template <> constexpr MessageKind kind_of<Stop>() { return MessageKind::stop; }
template <> constexpr MessageKind kind_of<Failure>() { return MessageKind::failure; }

constexpr std::size_t kEnvelopeBytes = 8;

std::vector<char> envelope(MessageKind kind);

// The kind a message says it is; throws ProtocolError (naming `from_rank`)
// when the envelope is not springbok's or of another protocol version.
MessageKind peek_kind(std::span<const char> bytes, int from_rank);

// Values in cereal's portable binary archive (fixed widths, one byte order),
// without an envelope: what messages, checkpoints and recorded genomes are made of.
template <class... T>
std::string portable_bytes(const T&... values) {
  std::ostringstream out(std::ios::binary);
  {
    cereal::PortableBinaryOutputArchive archive(out);
    archive(values...);
  }
  return std::move(out).str();
}

// Reads portable_bytes(values...) back into `values`; throws a std::exception
// (cereal's, or a ProtocolError for a class of another version) for bytes
// that do not decode, or that go on after the values.
template <class... T>
void read_portable_bytes(std::string_view bytes, T&... values) {
  CheckedInputArchive archive(bytes);
  archive(values...);
  if (archive.remaining() != 0)
    throw cereal::Exception(std::to_string(archive.remaining()) +
                            " bytes left over after the values: not what this build writes");
}

template <class T>
std::vector<char> encode(const T& message) {
  std::vector<char> bytes = envelope(kind_of<T>());
  const std::string body = portable_bytes(message);
  bytes.insert(bytes.end(), body.begin(), body.end());
  return bytes;
}

[[noreturn]] void throw_undecodable(MessageKind kind, int from_rank, const std::string& what);

template <class T>
T decode(std::span<const char> bytes, int from_rank) {
  const MessageKind kind = peek_kind(bytes, from_rank);
  if (kind != kind_of<T>())
    throw_undecodable(kind_of<T>(), from_rank, std::string("it is a ") + kind_name(kind) + " message");
  T message;
  try {
    read_portable_bytes(std::string_view(bytes.data() + kEnvelopeBytes, bytes.size() - kEnvelopeBytes), message);
  } catch (const std::exception& e) {
    throw_undecodable(kind, from_rank, e.what());
  }
  return message;
}

// 64-bit FNV-1a of some bytes: a checksum that is the same on every machine.
std::uint64_t fnv1a(std::string_view bytes);

}  // namespace springbok::proto
