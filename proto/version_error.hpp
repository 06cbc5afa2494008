// The errors a message can raise while it is decoded.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace springbok::proto {

// A message that cannot be decoded: wrong magic or protocol, truncated,
// trailing bytes, a class of another version. The codec adds who sent it.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline void require_version(const char* type, std::uint32_t got, std::uint32_t expected) {
  if (got != expected)
    throw ProtocolError(std::string(type) + " is of class version " + std::to_string(got) + ", this build reads " +
                        std::to_string(expected));
}

}  // namespace springbok::proto
