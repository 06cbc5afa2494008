// The wire decoders (proto/codec.hpp): any bytes give the message their
// envelope names, or a ProtocolError; what decodes re-encodes to the same
// bytes. An input without springbok's magic is one of the envelope-less
// payloads the run file and the migrant files hold, its first byte saying
// which: 'C' a checkpoint (config and archipelago), 'M' migrants, 'G' a
// genome; what decodes re-encodes to the same bytes too.
#include <cstdint>
#include <cstring>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "evolution/serialize.hpp"
#include "fuzz_support.hpp"
#include "proto/codec.hpp"
#include "proto/messages.hpp"
#include "proto/serialize_types.hpp"

using namespace springbok;

namespace {

// cereal's portable archive starts with a byte saying its byte order (1:
// little-endian, 0: big-endian); the values are written back in the order the
// input used
bool little_endian(std::string_view body) { return body.empty() || body[0] == 1; }

template <class... T>
std::string bytes_in_order(bool little, const T&... values) {
  using Options = cereal::PortableBinaryOutputArchive::Options;
  std::ostringstream out(std::ios::binary);
  {
    cereal::PortableBinaryOutputArchive archive(out, little ? Options::LittleEndian() : Options::BigEndian());
    archive(values...);
  }
  return std::move(out).str();
}

template <class T>
void message(std::span<const char> bytes) {
  T decoded;
  try {
    decoded = proto::decode<T>(bytes, 1);
  } catch (const proto::ProtocolError&) {
    return;
  }
  const std::vector<char> head = proto::envelope(proto::kind_of<T>());
  const std::string_view body(bytes.data() + proto::kEnvelopeBytes, bytes.size() - proto::kEnvelopeBytes);
  const std::string again = std::string(head.begin(), head.end()) + bytes_in_order(little_endian(body), decoded);
  fuzz::require(again == std::string_view(bytes.data(), bytes.size()), "a decoded message re-encodes to its bytes");
}

template <class... T>
void payload(std::string_view bytes) {
  std::tuple<T...> decoded;
  try {
    std::apply([&](T&... values) { proto::read_portable_bytes(bytes, values...); }, decoded);
  } catch (const std::exception&) {
    return;
  }
  const std::string again =
      std::apply([&](const T&... values) { return bytes_in_order(little_endian(bytes), values...); }, decoded);
  fuzz::require(again == bytes, "a decoded payload re-encodes to its bytes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
  if (size >= 4 && std::memcmp(data, "SBOK", 4) == 0) {
    proto::MessageKind kind;
    try {
      kind = proto::peek_kind(bytes, 1);
    } catch (const proto::ProtocolError&) {
      return 0;
    }
    switch (kind) {
      case proto::MessageKind::setup: message<proto::Setup>(bytes); break;
      case proto::MessageKind::ready: message<proto::Ready>(bytes); break;
      case proto::MessageKind::request: message<proto::EvaluationRequest>(bytes); break;
      case proto::MessageKind::result: message<proto::EvaluationResult>(bytes); break;
      case proto::MessageKind::stop: message<proto::Stop>(bytes); break;
      case proto::MessageKind::failure: message<proto::Failure>(bytes); break;
    }
    return 0;
  }
  if (size == 0) return 0;
  const std::string_view body(bytes.data() + 1, size - 1);
  switch (data[0]) {
    case 'C': payload<EvolutionConfig, ArchipelagoState>(body); break;
    case 'M': payload<std::vector<Individual>>(body); break;
    case 'G': payload<Genome>(body); break;
    default: break;
  }
  return 0;
}
