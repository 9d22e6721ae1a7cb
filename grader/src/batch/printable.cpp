#include "batch/printable.h"

#include <cstdint>
#include <cstdio>

namespace shadelab::grader::detail {
namespace {

// The UTF-8 sequence starting at text[i]: its code point and length, or
// length 0 when it is not valid UTF-8 (overlong forms and surrogates included).
std::pair<std::uint32_t, std::size_t> decode(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  const std::size_t length = b0 >= 0xF0 ? 4 : b0 >= 0xE0 ? 3 : b0 >= 0xC2 ? 2 : 0;
  if (length == 0 || b0 > 0xF4 || i + length > text.size()) return {0, 0};
  std::uint32_t cp = b0 & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0, 0};
    cp = cp << 6 | (byte(i + k) & 0x3F);
  }
  const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < least[length] || cp > 0x10FFFF || (cp >= 0xD800 && cp < 0xE000)) return {0, 0};
  return {cp, length};
}

bool isHiddenControl(std::uint32_t cp) {
  return (cp >= 0x80 && cp < 0xA0) || (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

// "\xff" for a byte, "\u{202E}" or "U+202E" for a code point.
std::string hex(const char* prefix, std::uint32_t value, int digits, const char* suffix = "") {
  char text[16];
  std::snprintf(text, sizeof text, "%s%0*X%s", prefix, digits, static_cast<unsigned>(value), suffix);
  return text;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto [cp, length] = decode(text, i);
    if (length == 0) {
      out += hex("\\x", static_cast<unsigned char>(text[i]), 2);
      ++i;
      continue;
    }
    if (cp == '\\') out += "\\\\";
    else if (cp == '\n') out += "\\n";
    else if (cp == '\r') out += "\\r";
    else if (cp == '\t') out += "\\t";
    else if (cp < 0x20 || cp == 0x7F) out += hex("\\x", cp, 2);
    else if (isHiddenControl(cp)) out += hex("\\u{", cp, 4, "}");
    else out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string unprintableReason(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto [cp, length] = decode(text, i);
    if (length == 0) return "the byte " + hex("\\x", static_cast<unsigned char>(text[i]), 2) + ", which is not UTF-8";
    if (cp == '\n') return "a line feed (\\n)";
    if (cp == '\r') return "a carriage return (\\r)";
    if (cp == '\t') return "a tab (\\t)";
    if (cp < 0x20 || cp == 0x7F) return "the control character " + hex("\\x", cp, 2);
    if (isHiddenControl(cp)) return "the invisible control character " + hex("U+", cp, 4);
    i += length;
  }
  return "";
}

}  // namespace shadelab::grader::detail
