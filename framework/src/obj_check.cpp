// Framework internals: students need not read this.
#include "obj_check.h"

#include "shadelab/meshes.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

namespace shadelab::meshes::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// The line for a message: at most 60 characters, control bytes as \xNN.
std::string shown(std::string_view line) {
  std::string out;
  for (const char c : line.substr(0, 60)) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  if (line.size() > 60) out += "...";
  return "\"" + out + "\"";
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// What is wrong with `word` as a coordinate, or "" when it is a finite number
// that fits in a float (tinyobjloader's real_t).
std::string numberProblem(std::string_view word) {
  std::string_view digits = word;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);  // from_chars takes no '+'
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) return "\"" + std::string(word) + "\" does not fit in a float";
  if (error != std::errc() || end != digits.data() + digits.size())
    return "\"" + std::string(word) + "\" is not a number";
  if (!std::isfinite(value)) return "\"" + std::string(word) + "\" is not a finite number";
  if (std::abs(value) > double(std::numeric_limits<float>::max()))
    return "\"" + std::string(word) + "\" does not fit in a float";
  return "";
}

// "v", "v/vt", "v//vn" or "v/vt/vn" with nonzero integers (negative: counted
// back from the last one); what is wrong, or "".
std::string referenceProblem(std::string_view word) {
  const std::string quoted = "\"" + std::string(word) + "\"";
  const std::string form = quoted + " is not a vertex reference: write v, v/vt, v//vn or v/vt/vn with whole numbers";
  std::size_t start = 0;
  for (int part = 0; part < 3 && start <= word.size(); ++part) {
    const std::size_t slash = std::min(word.find('/', start), word.size());
    const std::string_view index = word.substr(start, slash - start);
    const bool last = slash == word.size();
    if (index.empty()) {
      if (part != 1 || last) return form;  // only the texture coordinate may be left out ("1//2")
    } else {
      int value = 0;
      const char* first = index.data() + (index[0] == '+' ? 1 : 0);
      const auto [end, error] = std::from_chars(first, index.data() + index.size(), value);
      if (error == std::errc::result_out_of_range) return quoted + ": the index is too large";
      if (error != std::errc() || end != index.data() + index.size()) return form;
      if (value == 0)
        return quoted + ": OBJ counts vertices from 1 (negative indices count back from the last one), so 0 is no index";
    }
    if (last) return "";
    start = slash + 1;
  }
  return form;  // a fourth part
}

// tinyobjloader's mtllib names: split at spaces, a backslash escapes the next character.
void appendMtlNames(std::string_view rest, std::size_t line, std::vector<MtlReference>& names) {
  std::string name;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '\\' && i + 1 < rest.size()) {
      name += rest[++i];
    } else if (rest[i] == ' ') {
      if (!name.empty()) names.push_back({name, line});
      name.clear();
    } else {
      name += rest[i];
    }
  }
  if (!name.empty()) names.push_back({name, line});
}

}  // namespace

std::vector<MtlReference> checkObjText(const std::string& text, const std::string& name) {
  std::vector<MtlReference> mtl_names;
  std::size_t number = 0, at = 0;
  while (at < text.size()) {
    std::size_t end = at;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view line(text.data() + at, end - at);
    at = end + (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n' ? 2 : 1);
    ++number;

    const auto fail = [&](const std::string& what) {
      throw MeshError(name + ":" + std::to_string(number) + ": error: " + what + ", in " + shown(line));
    };
    std::size_t first = 0;
    while (first < line.size() && isBlank(line[first])) ++first;
    if (first == line.size() || line[first] == '#') continue;
    const std::string_view content = line.substr(first, line.find('#', first) - first);
    const auto w = words(content);
    const std::string_view key = w.front();
    const std::size_t n = w.size() - 1;  // the values after the keyword

    if (key == "mtllib") {  // the whole rest of the line: a name may hold '#'
      if (line.size() > first + 7) appendMtlNames(line.substr(first + 7), number, mtl_names);
      continue;
    }
    const bool coordinates = key == "v" || key == "vt" || key == "vn";
    if (coordinates) {
      for (std::size_t k = 1; k <= n; ++k)
        if (const std::string problem = numberProblem(w[k]); !problem.empty()) fail(problem);
      // tinyobjloader reads "v x y z" with an optional colour r g b (a 4th value, w, is ignored).
      if (key == "v" && n != 3 && n != 4 && n != 6)
        fail("\"v\" needs x y z (optionally w, or a colour r g b); it has " + std::to_string(n) + " numbers");
      if (key == "vt" && (n < 1 || n > 3))
        fail("\"vt\" needs u [v [w]]; it has " + std::to_string(n) + " numbers");
      if (key == "vn" && n != 3) fail("\"vn\" needs x y z; it has " + std::to_string(n) + " numbers");
    } else if (key == "f" || key == "l" || key == "p") {
      for (std::size_t k = 1; k <= n; ++k)
        if (const std::string problem = referenceProblem(w[k]); !problem.empty()) fail(problem);
      const std::size_t least = key == "f" ? 3 : key == "l" ? 2 : 1;
      const char* what = key == "f" ? "a face (\"f\")" : key == "l" ? "a line (\"l\")" : "a point list (\"p\")";
      if (n < least)
        fail(std::string(what) + " needs at least " + std::to_string(least) + (least == 1 ? " vertex" : " vertices") +
             "; it has " + std::to_string(n));
    }
  }
  return mtl_names;
}

}  // namespace shadelab::meshes::detail
