#include "look_source.h"

#include "shadelab/atomic_file.h"
#include "shadelab/scene_names.h"

#include <charconv>
#include <fstream>
#include <iterator>
#include <regex>

namespace shadelab::viewer {

namespace {

// The C++ names of the looks, as lighting_types.h spells them.
const char* enumerator(MaterialLook look) {
  switch (look) {
    case MaterialLook::Gold: return "Gold";
    case MaterialLook::Silver: return "Silver";
    case MaterialLook::RedPlastic: return "RedPlastic";
    case MaterialLook::WhitePlastic: return "WhitePlastic";
    case MaterialLook::Clay: return "Clay";
  }
  return "?";
}

// The shortest text that reads back as this float, with an f suffix.
std::string literal(float value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  std::string s(text, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::string colour(const Color4& c) {
  return "{" + literal(c.r) + ", " + literal(c.g) + ", " + literal(c.b) + ", " + literal(c.a) + "}";
}

// Where the statement after position `from` ends (one past its ';'), if it is
// `break;` or a single `return ...;` with balanced brackets; npos otherwise.
std::size_t simpleStatementEnd(const std::string& s, std::size_t from) {
  if (s.compare(from, 6, "break;") == 0) return from + 6;
  if (s.compare(from, 6, "return") != 0) return std::string::npos;
  int depth = 0;
  for (std::size_t i = from + 6; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '{' || c == '(') ++depth;
    if (c == '}' || c == ')') --depth;
    if (depth < 0 || c == '"' || c == '\'' || s.compare(i, 2, "//") == 0 || s.compare(i, 2, "/*") == 0)
      return std::string::npos;  // a comment or a string inside: not one of ours
    if (c == ';' && depth == 0) return i + 1;
  }
  return std::string::npos;
}

}  // namespace

std::string lookReturnStatement(const Material& m) {
  return "return {" + colour(m.ambient) + ", " + colour(m.diffuse) + ", " + colour(m.specular) + ", " +
         colour(m.emission) + ", " + literal(m.shininess) + "};";
}

std::string withLookWritten(const std::string& source, MaterialLook look, const Material& material) {
  const std::string name(scene_names::nameOf(scene_names::kMaterialLooks, look));
  const std::string statement = lookReturnStatement(material);
  const std::regex label(std::string("case\\s+MaterialLook::") + enumerator(look) + "\\s*:[ \\t]*");
  auto found = std::sregex_iterator(source.begin(), source.end(), label);
  const std::ptrdiff_t count = std::distance(found, std::sregex_iterator());
  if (count != 1)
    throw LookSourceError("lookMaterial's source has " + std::to_string(count) + " `case MaterialLook::" +
                          enumerator(look) + ":`, not one; write " + name + "'s case yourself: " + statement);
  const std::size_t start = std::size_t(found->position() + found->length());
  const std::size_t end = simpleStatementEnd(source, start);
  if (end == std::string::npos)
    throw LookSourceError("the case for " + name + " holds code of your own, which the viewer leaves alone; "
                          "replace it yourself with: " + statement);
  return source.substr(0, start) + statement + source.substr(end);
}

void writeLookInto(const std::filesystem::path& file, MaterialLook look, const Material& material) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LookSourceError("cannot read " + file.string());
  const std::string source((std::istreambuf_iterator<char>(in)), {});
  writeFileAtomically(file, withLookWritten(source, look, material));
}

}  // namespace shadelab::viewer
