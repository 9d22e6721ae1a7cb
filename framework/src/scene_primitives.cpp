// Framework internals: students need not read this.
// The scene schema's points and lines (docs/scenes.md, "Points and lines"): a
// "vertices" mesh drawn as "points" or "lines", a mesh's "polygon_mode", and
// what a scene holding them may hold besides.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scene_reader.h"
#include "shadelab/scene_names.h"

namespace shadelab {

bool usesPointsOrLines(const Scene& scene) {
  return std::any_of(scene.objects.begin(), scene.objects.end(), drawsPointsOrLines);
}

}  // namespace shadelab

namespace shadelab::detail {

namespace {
// GL_ALIASED_POINT_SIZE_RANGE and GL_ALIASED_LINE_WIDTH_RANGE on llvmpipe are
// [1, 255]; a larger size would be clamped by GL and not by the C++ track.
constexpr float kMaxPixelSize = 255;
const std::string kSizeRule = "(0, 255] pixels (GL rejects <= 0 with GL_INVALID_VALUE, clamps beyond 255)";
}  // namespace

float SceneReader::pixelSize(const JsonNode& node) const {
  const float size = floating(node);
  if (!(size > 0) || size > kMaxPixelSize)
    fail(node, node.path + " must be in " + kSizeRule + "; got " + shown(*node));
  // GL rounds a size to the nearest integer and leaves halves open (Mesa rounds
  // a point's down and a line's up): correct code may go either way there.
  if (size - std::floor(size) == 0.5f)
    fail(node, node.path + " is " + shown(*node) + ", halfway between two pixel sizes, which GL may round "
                           "either way; give " + shortNumber(size - 0.1f) + " or " + shortNumber(size + 0.1f));
  return size;
}

// {"kind": "vertices", "positions": [[x, y, z], ...]}: one vertex per entry,
// in order, for the points or lines drawn from them ([x, y] means z = 0).
Mesh SceneReader::parseVertices(const JsonNode& node, MeshSpec& spec) const {
  checkKeys(node, {"kind", "positions"}, " (a mesh of kind \"vertices\")");
  const auto list = member(node, "positions");
  if (!list) fail(node, name(node) + " of kind \"vertices\" needs \"positions\": [[x, y, z], ...]");
  expectArray(*list, "vertex positions, e.g. [[0, 0, 0], [1, 1, 0]]");
  Mesh mesh;
  for (std::size_t i = 0; i < (*list)->size(); ++i) {
    const auto v = floats(element(*list, i), {2, 3}, "[x, y] or [x, y, z]");
    mesh.positions.emplace_back(v[0], v[1], v.size() == 3 ? v[2] : 0.0f);
    mesh.indices.push_back(static_cast<std::uint32_t>(i));
  }
  spec.positions = mesh.positions;
  return mesh;
}

// "points": {"size": s}; "lines": {"kind", "width", "stipple": {"factor",
// "pattern"}}; "polygon_mode": {"mode": "line", "width": w} or {"mode":
// "point", "size": s}.
void SceneReader::parsePointsAndLines(const JsonNode& node, Object& object) const {
  const bool vertices = object.mesh_spec.kind == MeshSpec::Kind::Vertices;
  if (auto n = member(node, "points")) {
    expectObject(*n, "{\"size\": 4}");
    checkKeys(*n, {"size"});
    object.point_size = 1.0f;
    if (auto size = member(*n, "size")) object.point_size = pixelSize(*size);
  }
  if (auto n = member(node, "lines")) {
    if (object.point_size) failAtKey(*n, name(node) + " has both \"points\" and \"lines\"; keep one of them");
    expectObject(*n, "{\"kind\": \"strip\", \"width\": 3, \"stipple\": {\"factor\": 2, \"pattern\": \"0x0F0F\"}}");
    checkKeys(*n, {"kind", "width", "stipple"});
    ex01::LineStyle style;
    if (auto kind = member(*n, "kind")) style.kind = choice(*kind, scene_names::kLineKinds);
    if (auto width = member(*n, "width")) style.width = pixelSize(*width);
    if (auto stipple = member(*n, "stipple")) {
      expectObject(*stipple, "{\"factor\": 2, \"pattern\": \"0x0F0F\"}");
      checkKeys(*stipple, {"factor", "pattern"});
      style.stippled = true;
      if (auto factor = member(*stipple, "factor")) style.stipple.factor = integer(*factor, 1, 256);
      if (auto pattern = member(*stipple, "pattern")) style.stipple.pattern = stipplePattern(*pattern);
    }
    object.lines = style;
  }
  const bool drawn_as_vertices = object.point_size || object.lines;
  if (vertices && !drawn_as_vertices)
    fail(*member(node, "mesh"), name(node) + "'s mesh is bare \"vertices\"; draw them with \"points\": "
                                             "{\"size\": 4} or \"lines\": {\"kind\": \"strip\"}");
  if (drawn_as_vertices && !vertices)
    failAtKey(*member(node, object.point_size ? "points" : "lines"),
              name(node) + " draws its mesh's vertices one by one, so its mesh must be {\"kind\": \"vertices\", "
                           "\"positions\": [...]}; to draw a mesh's edges or corners, use \"polygon_mode\"");
  if (object.lines) {
    const std::size_t n = object.mesh.positions.size();
    const bool pairs = object.lines->kind == ex01::LineKind::Lines;
    if (n < 2 || (pairs && n % 2 != 0))
      fail(*member(node, "mesh"), name(node) + " has " + std::to_string(n) + " positions; " +
                                      (pairs ? "\"lines\" pairs them, so give an even number"
                                             : "a strip or loop needs at least 2"));
  }
  if (auto n = member(node, "polygon_mode")) {
    if (vertices) failAtKey(*n, "\"polygon_mode\" draws a mesh's polygons as lines or points; a \"vertices\" "
                                "mesh has none: remove it");
    expectObject(*n, "{\"mode\": \"line\", \"width\": 2}");
    const auto mode = member(*n, "mode");
    if (!mode) fail(*n, n->path + " needs a \"mode\": \"line\" or \"point\"");
    object.polygon_mode = choice(*mode, scene_names::kPolygonModes);
    const bool points = object.polygon_mode == ex01::PolygonMode::Point;
    checkKeys(*n, {"mode", points ? "size" : "width"}, points ? " (point mode has a \"size\")"
                                                               : " (line and fill modes have a \"width\")");
    if (auto size = member(*n, points ? "size" : "width")) object.polygon_mode_size = pixelSize(*size);
  }
}

// A pattern as glLineStipple takes it: an integer in [0, 65535] or a string of
// hexadecimal digits, "0x0F0F", as the lecture writes it.
std::uint16_t SceneReader::stipplePattern(const JsonNode& node) const {
  if (node->is_number_integer()) return static_cast<std::uint16_t>(integer(node, 0, 0xFFFF));
  const std::string text = node->is_string() ? string(node) : "";
  std::size_t used = 0;
  unsigned long value = 0;
  try {
    value = std::stoul(text, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || value > 0xFFFF)
    fail(node, node.path + " must be 16 bits, bit 0 first: an integer in [0, 65535] or hexadecimal like "
                           "\"0x0F0F\"; got " + shown(*node));
  return static_cast<std::uint16_t>(value);
}

// A scene with points or lines: the phong pipeline rasterises them on the CPU
// with the student's EX1.9-EX1.11 and nothing else, so every object is drawn
// that way, in one color, unlit, untextured, without fog.
void SceneReader::checkPointsAndLines(const JsonNode& root, const Scene& scene) const {
  if (!usesPointsOrLines(scene)) return;
  const JsonNode objects = *member(root, "objects");
  std::size_t first = 0;
  while (!drawsPointsOrLines(scene.objects[first])) ++first;
  const JsonNode object = element(objects, first);
  const JsonNode key = firstOf(object, {"points", "lines", "polygon_mode"});
  if (scene.pipeline == Pipeline::Gouraud)
    failAtKey(key, key.path + " is rasterised by GL (\"gl\") or by your EX1.9-EX1.11 (\"phong\"); the gouraud "
                              "pipeline lights vertices, which points and lines here are not");
  for (const char* unlit : {"lights", "fog", "background_cube_map"})
    if (auto n = member(root, unlit))
      failAtKey(*n, std::string("a scene with points or lines is unlit and unfogged here; remove its \"") +
                        unlit + "\"");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const JsonNode node = element(objects, i);
    if (!drawsPointsOrLines(o))
      fail(node, name(node) + " is a filled mesh in a scene with points or lines, which the phong pipeline "
                              "draws without triangles; give it \"polygon_mode\" or move it to another scene");
    for (const char* key_name : {"texture", "texcoords", "colors", "colors_ub", "draw", "color_material", "look"})
      if (auto n = member(node, key_name))
        failAtKey(*n, name(node) + " is drawn as points or lines in its one \"color\"; remove its \"" +
                          key_name + "\"");
  }
}

}  // namespace shadelab::detail
