// Text read from a file, made safe to print: a damaged file's text may hold
// any bytes, and a terminal or a JSON document must not receive them raw.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace springbok {

// The length of the well-formed UTF-8 sequence at text[at] (1 to 4; no
// overlong forms, surrogates or code points past U+10FFFF), 0 when there is none.
inline std::size_t utf8_sequence(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(at);
  if (b < 0x80) return 1;
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;   // the second byte's range
  if (b >= 0xC2 && b <= 0xDF) n = 2;
  else if (b == 0xE0) n = 3, low = 0xA0;
  else if (b >= 0xE1 && b <= 0xEC) n = 3;
  else if (b == 0xED) n = 3, high = 0x9F;
  else if (b >= 0xEE && b <= 0xEF) n = 3;
  else if (b == 0xF0) n = 4, low = 0x90;
  else if (b >= 0xF1 && b <= 0xF3) n = 4;
  else if (b == 0xF4) n = 4, high = 0x8F;
  else return 0;
  if (at + n > text.size()) return 0;
  if (byte(at + 1) < low || byte(at + 1) > high) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(at + k) < 0x80 || byte(at + k) > 0xBF) return 0;
  return n;
}

inline bool valid_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = utf8_sequence(text, at);
    if (n == 0) return false;
    at += n;
  }
  return true;
}

// `text` with every byte that is not well-formed UTF-8, every control
// character and the backslash written as \xNN (\\ for the backslash), so
// that what is printed is valid UTF-8, on one line, and says which bytes
// the file holds: "config\x8c/default.toml".
inline std::string printable(std::string_view text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = utf8_sequence(text, at);
    const auto b = static_cast<unsigned char>(text[at]);
    if (n == 1 && b == '\\') {
      out += "\\\\";
    } else if (n == 0 || (n == 1 && (b < 0x20 || b == 0x7F))) {
      out += "\\x";
      out += hex[b >> 4];
      out += hex[b & 0xF];
    } else {
      out.append(text.substr(at, n));
      at += n;
      continue;
    }
    ++at;
  }
  return out;
}

// For a JSON document: the text itself when it is valid UTF-8 (JSON escapes
// control characters itself), else printable(text).
inline std::string json_text(std::string_view text) {
  return valid_utf8(text) ? std::string(text) : printable(text);
}

}  // namespace springbok
