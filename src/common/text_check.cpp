#include "safe_locomotion/common/text_check.hpp"

#include <cstddef>
#include <cstdint>

namespace safe_locomotion {
namespace {

// Length of the UTF-8 sequence starting with `lead` (0: not a valid lead byte).
int sequenceLength(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

// Length of the well-formed sequence at `i` (0 when there is none) and its code point.
int decodeAt(const std::string& text, std::size_t i, std::uint32_t* point) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const int length = sequenceLength(bytes[i]);
  if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) return 0;
  std::uint32_t value = length == 1 ? bytes[i] : bytes[i] & (0x7Fu >> length);
  for (int k = 1; k < length; ++k) {
    if ((bytes[i + k] & 0xC0) != 0x80) return 0;
    value = (value << 6) | (bytes[i + k] & 0x3Fu);
  }
  const bool overlong = (length == 3 && value < 0x800) || (length == 4 && value < 0x10000);
  if (overlong || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF) return 0;
  *point = value;
  return length;
}

bool isControl(std::uint32_t point) { return point < 0x20 || point == 0x7F; }

}  // namespace

std::string textProblem(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t point = 0;
    const int length = decodeAt(text, i, &point);
    if (length == 0) return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    if (isControl(point)) {
      return "must not contain control characters (character " + std::to_string(point) + " at byte " +
             std::to_string(i) + ")";
    }
    i += static_cast<std::size_t>(length);
  }
  return {};
}

std::string printableText(const std::string& text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string printable;
  printable.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t point = 0;
    const int length = decodeAt(text, i, &point);
    if (length > 0 && !isControl(point)) {
      printable.append(text, i, static_cast<std::size_t>(length));
      i += static_cast<std::size_t>(length);
    } else {
      const auto byte = static_cast<unsigned char>(text[i]);
      printable += "\\x";
      printable += kHex[byte >> 4];
      printable += kHex[byte & 0xF];
      ++i;  // one byte at a time: the next may start a valid sequence
    }
  }
  return printable;
}

}  // namespace safe_locomotion
