// Numbers in reports (internal): `v` with `digits` decimals, as printf's %.*f.
#pragma once

#include <cstdio>
#include <string>

namespace shadelab::grader::detail {

inline std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace shadelab::grader::detail
