// Text inside HTML and XML reports (internal).
#pragma once

#include <string>

namespace shadelab::grader::detail {

// &, <, >, " and ' escaped; control characters XML 1.0 forbids (even escaped)
// dropped, so any message a student's code produced can be shown.
inline std::string escapeMarkup(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

}  // namespace shadelab::grader::detail
