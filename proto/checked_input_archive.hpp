// Reading cereal's portable binary archive from bytes that come from
// elsewhere (messages, checkpoints, migrant files, recorded genomes). It reads
// exactly what cereal::PortableBinaryOutputArchive writes, but refuses, with a
// cereal::Exception, what cereal's own input archive would trust:
//  - a length (of a vector or a string) of more elements than bytes are left,
//    which cereal would allocate before finding the bytes missing: twenty
//    bytes could ask for gigabytes;
//  - a boolean stored as other than 0 or 1, which cereal would copy into a
//    bool, a value a bool cannot hold;
//  - a byte order other than 0 or 1, which cereal would take for big-endian.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include <cereal/archives/portable_binary.hpp>
#include <cereal/cereal.hpp>

namespace springbok::proto {

class CheckedInputArchive : public cereal::InputArchive<CheckedInputArchive, cereal::AllowEmptyClassElision> {
 public:
  // Reads the byte order the bytes say they are in: their first byte, 1 for
  // little-endian, 0 for big-endian (cereal would take any other value for
  // big-endian).
  explicit CheckedInputArchive(std::string_view bytes)
      : cereal::InputArchive<CheckedInputArchive, cereal::AllowEmptyClassElision>(this), bytes_(bytes) {
    std::uint8_t little = 0;
    loadBinary<1>(&little, 1);
    if (little > 1)
      throw cereal::Exception("a byte order of " + std::to_string(little) + ", not 0 (big-endian) or 1 (little-endian)");
    swap_ = little != cereal::portable_binary_detail::is_little_endian();
  }

  template <std::streamsize DataSize>
  void loadBinary(void* data, std::streamsize size) {
    const auto n = static_cast<std::size_t>(size);
    if (n == 0) return;   // an empty vector's data() may be null
    if (n > remaining())
      throw cereal::Exception("Failed to read " + std::to_string(n) + " bytes: " + std::to_string(remaining()) +
                              " left");
    std::memcpy(data, bytes_.data() + at_, n);
    at_ += n;
    if (swap_)
      for (std::size_t i = 0; i < n; i += DataSize)
        cereal::portable_binary_detail::swap_bytes<DataSize>(static_cast<std::uint8_t*>(data) + i);
  }

  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
  bool swap_ = false;
};

template <class T>
std::enable_if_t<std::is_arithmetic_v<T>> CEREAL_LOAD_FUNCTION_NAME(CheckedInputArchive& ar, T& t) {
  if constexpr (std::is_same_v<T, bool>) {
    std::uint8_t stored = 0;
    ar.template loadBinary<1>(&stored, 1);
    if (stored > 1) throw cereal::Exception("a boolean stored as " + std::to_string(stored) + ", not 0 or 1");
    t = stored == 1;
  } else {
    static_assert(!std::is_floating_point_v<T> || std::numeric_limits<T>::is_iec559);
    ar.template loadBinary<sizeof(T)>(std::addressof(t), sizeof(t));
  }
}

template <class T>
void CEREAL_LOAD_FUNCTION_NAME(CheckedInputArchive& ar, cereal::NameValuePair<T>& t) {
  ar(t.value);
}

// every element takes at least one byte
template <class T>
void CEREAL_LOAD_FUNCTION_NAME(CheckedInputArchive& ar, cereal::SizeTag<T>& t) {
  ar(t.size);
  if (t.size > ar.remaining())
    throw cereal::Exception("a length of " + std::to_string(t.size) + " elements, with " +
                            std::to_string(ar.remaining()) + " bytes left");
}

template <class T>
void CEREAL_LOAD_FUNCTION_NAME(CheckedInputArchive& ar, cereal::BinaryData<T>& bd) {
  using Element = std::remove_pointer_t<T>;
  ar.template loadBinary<sizeof(Element)>(bd.data, static_cast<std::streamsize>(bd.size));
}

}  // namespace springbok::proto

// what cereal checks load_minimal (enums) against: the archive that writes these bytes
namespace cereal::traits::detail {
template <>
struct get_output_from_input<springbok::proto::CheckedInputArchive> {
  using type = PortableBinaryOutputArchive;
};
}  // namespace cereal::traits::detail
