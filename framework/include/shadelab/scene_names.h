// Framework internals: students need not read this.
// Every enum name a scene file uses, once: the reader accepts them (and
// suggests the nearest on a typo), the writer writes them, the viewer shows them.
#pragma once

#include "shadelab/json_reader.h"
#include "shadelab/scene.h"

#include <optional>
#include <span>
#include <string_view>
#include <utility>

namespace shadelab::scene_names {

inline constexpr EnumName<Pipeline> kPipelines[] = {
    {"gl", Pipeline::Gl}, {"gouraud", Pipeline::Gouraud}, {"phong", Pipeline::Phong}};
inline constexpr EnumName<ex01::ShadeModel> kShadeModels[] = {
    {"smooth", ex01::ShadeModel::Smooth}, {"flat", ex01::ShadeModel::Flat}};
inline constexpr EnumName<ex02::SpecularModel> kSpecularModels[] = {
    {"blinn", ex02::SpecularModel::Blinn}, {"phong", ex02::SpecularModel::Phong}};
inline constexpr EnumName<Camera::Projection> kProjections[] = {
    {"orthographic", Camera::Projection::Orthographic}, {"perspective", Camera::Projection::Perspective}};
inline constexpr EnumName<GlDraw> kDraws[] = {{"parallelogram", GlDraw::Parallelogram},
                                              {"colored_mesh_3f", GlDraw::ColoredMesh3f},
                                              {"colored_mesh_3ub", GlDraw::ColoredMesh3ub},
                                              {"framework", GlDraw::Framework}};
inline constexpr EnumName<ex04::FogMode> kFogModes[] = {
    {"linear", ex04::FogMode::Linear}, {"exp", ex04::FogMode::Exp}, {"exp2", ex04::FogMode::Exp2}};
inline constexpr EnumName<ColorMaterialMode> kColorMaterialModes[] = {
    {"none", ColorMaterialMode::None},         {"ambient", ColorMaterialMode::Ambient},
    {"diffuse", ColorMaterialMode::Diffuse},   {"specular", ColorMaterialMode::Specular},
    {"emission", ColorMaterialMode::Emission}, {"ambient_and_diffuse", ColorMaterialMode::AmbientAndDiffuse}};
inline constexpr EnumName<MaterialLook> kMaterialLooks[] = {{"gold", MaterialLook::Gold},
                                                          {"silver", MaterialLook::Silver},
                                                          {"red_plastic", MaterialLook::RedPlastic},
                                                          {"white_plastic", MaterialLook::WhitePlastic},
                                                          {"clay", MaterialLook::Clay}};
// glTexImage2D's format of client pixels: the components per pixel.
inline constexpr EnumName<int> kPixelFormats[] = {{"rgb", 3}, {"rgba", 4}};
inline constexpr EnumName<NormalSource> kNormals[] = {
    {"mesh", NormalSource::Mesh}, {"face", NormalSource::Face}, {"smooth", NormalSource::Smooth}};
inline constexpr EnumName<MeshSpec::Kind> kMeshKinds[] = {
    {"parallelogram", MeshSpec::Kind::Parallelogram}, {"triangle", MeshSpec::Kind::Triangle},
    {"quad", MeshSpec::Kind::Quad},                   {"polygon", MeshSpec::Kind::Polygon},
    {"cube", MeshSpec::Kind::Cube},                   {"sphere", MeshSpec::Kind::Sphere},
    {"plane", MeshSpec::Kind::Plane},                 {"torus", MeshSpec::Kind::Torus},
    {"obj", MeshSpec::Kind::Obj},                     {"vertices", MeshSpec::Kind::Vertices}};
inline constexpr EnumName<ex01::LineKind> kLineKinds[] = {
    {"lines", ex01::LineKind::Lines}, {"strip", ex01::LineKind::LineStrip}, {"loop", ex01::LineKind::LineLoop}};
inline constexpr EnumName<ex01::PolygonMode> kPolygonModes[] = {
    {"fill", ex01::PolygonMode::Fill}, {"line", ex01::PolygonMode::Line}, {"point", ex01::PolygonMode::Point}};
inline constexpr EnumName<LightKind> kLightKinds[] = {
    {"directional", LightKind::Directional}, {"point", LightKind::Point}, {"spot", LightKind::Spot}};
inline constexpr EnumName<TextureImageSpec::Source> kImageGenerators[] = {
    {"checkerboard", TextureImageSpec::Source::Checkerboard},
    {"uv_grid", TextureImageSpec::Source::UvGrid},
    {"gradient", TextureImageSpec::Source::Gradient}};
inline constexpr EnumName<Filter> kMagFilters[] = {{"nearest", Filter::Nearest}, {"linear", Filter::Linear}};
// GL_MIN_FILTER names one filter and a mipmap mode at once.
inline constexpr EnumName<std::pair<Filter, MipFilter>> kMinFilters[] = {
    {"nearest", {Filter::Nearest, MipFilter::None}},
    {"linear", {Filter::Linear, MipFilter::None}},
    {"nearest_mipmap_nearest", {Filter::Nearest, MipFilter::Nearest}},
    {"linear_mipmap_nearest", {Filter::Linear, MipFilter::Nearest}},
    {"nearest_mipmap_linear", {Filter::Nearest, MipFilter::Linear}},
    {"linear_mipmap_linear", {Filter::Linear, MipFilter::Linear}}};
inline constexpr EnumName<WrapMode> kWrapModes[] = {{"repeat", WrapMode::Repeat},
                                                    {"clamp_to_edge", WrapMode::ClampToEdge},
                                                    {"mirrored_repeat", WrapMode::MirroredRepeat},
                                                    {"clamp_to_border", WrapMode::ClampToBorder}};
inline constexpr EnumName<EnvMode> kEnvModes[] = {
    {"modulate", EnvMode::Modulate}, {"replace", EnvMode::Replace}, {"decal", EnvMode::Decal}};
// "texcoords" as a string: where an object's texture coordinates come from
// when not from its mesh.
inline constexpr EnumName<TexcoordSource> kTexcoordSources[] = {{"lat_long", TexcoordSource::LatLong},
                                                                 {"sphere_map", TexcoordSource::SphereMap},
                                                                 {"reflection_map", TexcoordSource::ReflectionMap}};

// The name of `value` in `table` ("" if it has none, which a complete table never gives).
template <class E, std::size_t N>
constexpr std::string_view nameOf(const EnumName<E> (&table)[N], const E& value) {
  for (const auto& row : table) {
    if (row.value == value) return row.name;
  }
  return {};
}

// The value named `name`, if the table has it.
template <class E, std::size_t N>
constexpr std::optional<E> valueOf(const EnumName<E> (&table)[N], std::string_view name) {
  for (const auto& row : table) {
    if (row.name == name) return row.value;
  }
  return std::nullopt;
}

}  // namespace shadelab::scene_names
