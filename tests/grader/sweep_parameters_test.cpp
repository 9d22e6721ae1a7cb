// The sweep's parameters on real scenes, at the ends of their ranges: what
// each changes in the scene, the limits it keeps, and the values it refuses.
#include "sweep/parameters.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace shadelab;
using namespace shadelab::grader::sweeps;

namespace {

Scene scene(const std::string& id) {
  const auto slash = id.find('/');
  return loadScene(std::string(SHADELAB_SOURCE_ROOT) + "/exercises/" + id.substr(0, slash) + "/scenes/" +
                   id.substr(slash + 1) + ".json");
}

std::string refusal(const Scene& s, const Settings& settings) {
  try {
    configured(s, settings);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SweepParameters, NoSettingsRemakeTheSceneAsItIs) {
  for (const char* id : {"02_lighting/coarse_highlight_gouraud", "03_texture/npot_photo_gl", "01_color/triangle_smooth_3f"}) {
    const Scene s = scene(id), same = configured(s, {});
    EXPECT_EQ(same.width, s.width) << id;
    ASSERT_EQ(same.objects.size(), s.objects.size()) << id;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_EQ(same.objects[i].mesh.positions, s.objects[i].mesh.positions) << id;
      if (s.objects[i].texture) {
        EXPECT_EQ(same.objects[i].texture->image.rgba, s.objects[i].texture->image.rgba) << id;
      }
    }
  }
}

TEST(SweepParameters, TessellationScalesSubdivisionsAndKeepsEachMinimum) {
  const Scene s = scene("02_lighting/coarse_highlight_gouraud");  // a 6 x 8 sphere
  EXPECT_EQ(configured(s, {{"tessellation", "2"}}).objects[0].mesh_spec.stacks, 12);
  EXPECT_EQ(configured(s, {{"tessellation", "2"}}).objects[0].mesh_spec.slices, 16);
  const Scene coarsest = configured(s, {{"tessellation", "0.0625"}});
  EXPECT_EQ(coarsest.objects[0].mesh_spec.stacks, 2) << "a sphere needs 2 stacks";
  EXPECT_EQ(coarsest.objects[0].mesh_spec.slices, 3) << "and 3 slices";
  EXPECT_EQ(configured(s, {{"tessellation", "16"}}).objects[0].mesh_spec.stacks, 96);
  EXPECT_NE(refusal(s, {{"tessellation", "17"}}).find("tessellation takes numbers from 0.0625 to 16"), std::string::npos);
  EXPECT_NE(refusal(s, {{"tessellation", "1e"}}).find("got \"1e\""), std::string::npos);
  EXPECT_NE(refusal(s, {{"tessellation", "nan"}}).find("tessellation takes"), std::string::npos);
  // The converged value: 4 times the finest swept, no more than 256 subdivisions or the range.
  const Knob* t = findKnob("tessellation");
  EXPECT_EQ(t->best(s, {"0.5", "1"}), "4");
  EXPECT_EQ(t->best(s, {"1", "8"}), "16");
  EXPECT_EQ(t->best(scene("02_lighting/clay_gouraud"), {"0.5", "1"}), "2") << "a 64 x 128 sphere stops at 256 slices";
  EXPECT_FALSE(t->applies(scene("01_color/parallelogram"))) << "nothing to subdivide";
}

TEST(SweepParameters, ImageSizeAndSupersamplingMultiplyWithinTheLargestImage) {
  const Scene s = scene("01_color/triangle_smooth_3f");  // 256 x 256
  const Scene small = configured(s, {{"supersampling", "4"}, {"size", "0.125"}});
  EXPECT_EQ(small.width, 128) << "size first (32), then 4 x 4 samples";
  EXPECT_EQ(configured(s, {{"supersampling", "8"}}).width, 2048);
  EXPECT_EQ(supersamplingOf({{"size", "0.5"}, {"supersampling", "3"}}), 3);
  EXPECT_EQ(supersamplingOf({}), 1);
  EXPECT_NE(refusal(s, {{"supersampling", "9"}}).find("supersampling takes numbers from 1 to 8"), std::string::npos);
  EXPECT_NE(refusal(s, {{"supersampling", "2.5"}}).find("integers"), std::string::npos);
  EXPECT_NE(refusal(s, {{"size", "1.5"}}).find("size takes numbers from 0.125 to 1"), std::string::npos);
  const Scene wide = scene("02_lighting/shininess_sweep_gouraud");  // 512 x 192
  EXPECT_EQ(configured(wide, {{"supersampling", "8"}}).width, 4096);
  EXPECT_EQ(findKnob("supersampling")->best(wide, {"1", "2", "4"}), "4") << "the converged render stays within 2048 px";
  EXPECT_EQ(findKnob("supersampling")->best(s, {"1", "2"}), "4");
}

TEST(SweepParameters, TextureKnobsChangeEveryTextureAndOnlyTextures) {
  const Scene s = scene("03_texture/npot_photo_gl");
  const Scene mipmapped = configured(s, {{"min_filter", "nearest_mipmap_linear"}, {"mag_filter", "nearest"}, {"rescale", "off"}});
  for (const Object& o : mipmapped.objects)
    if (o.texture) {
      EXPECT_EQ(o.texture->sampler.min, Filter::Nearest);
      EXPECT_EQ(o.texture->sampler.mip, MipFilter::Linear);
      EXPECT_TRUE(o.texture->mipmaps) << "a mipmap filter makes mipmaps";
      EXPECT_EQ(o.texture->sampler.mag, Filter::Nearest);
      EXPECT_FALSE(o.texture->rescale_to_power_of_two);
    }
  EXPECT_FALSE(configured(s, {{"min_filter", "linear"}}).objects[0].texture->mipmaps);
  EXPECT_NE(refusal(s, {{"min_filter", "cubic"}}).find("min_filter takes nearest, linear, nearest_mipmap_nearest"),
            std::string::npos);
  EXPECT_NE(refusal(s, {{"rescale", "yes"}}).find("rescale takes on or off"), std::string::npos);
  EXPECT_FALSE(findKnob("min_filter")->applies(scene("02_lighting/clay_gouraud")));
  EXPECT_FALSE(findKnob("texture_size")->applies(s)) << "a photo is not generated";
  const Scene board = scene("03_texture/horizon_gl");  // a 64 x 64 checkerboard
  EXPECT_EQ(configured(board, {{"texture_size", "0.0625"}}).objects[0].texture->image.width, 4);
  EXPECT_EQ(configured(board, {{"texture_size", "8"}}).objects[0].texture->image.width, 512);
}

TEST(SweepParameters, EachKindGetsItsDefaults) {
  const auto swept = [](const Scene& s) {
    std::vector<std::string> names;
    for (const Knob& k : knobs())
      if (k.applies(s) && !k.defaults(s).empty()) names.push_back(k.name);
    return names;
  };
  EXPECT_EQ(sceneKind(scene("01_color/triangle_smooth_3f")), "colour");
  EXPECT_EQ(swept(scene("01_color/triangle_smooth_3f")), (std::vector<std::string>{"size", "supersampling"}));
  EXPECT_EQ(swept(scene("02_lighting/coarse_highlight_gouraud")),
            (std::vector<std::string>{"pipeline", "tessellation", "supersampling"}));
  EXPECT_EQ(findKnob("pipeline")->defaults(scene("02_lighting/spot_gl")), (std::vector<std::string>{"gl", "gouraud", "phong"}));
  EXPECT_EQ(swept(scene("03_texture/npot_photo_gl")), (std::vector<std::string>{"min_filter", "rescale", "supersampling"}));
  EXPECT_EQ(swept(scene("03_texture/horizon_gl")), (std::vector<std::string>{"min_filter", "supersampling"}));
  EXPECT_EQ(findKnob("supersampling")->defaults(scene("02_lighting/shininess_sweep_gouraud")),
            (std::vector<std::string>{"1", "2", "4"}));
}
