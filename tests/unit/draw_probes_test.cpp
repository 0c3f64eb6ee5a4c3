// The forward pass's per-draw probe lists (passes/draw_probes.hpp): a draw lists the local
// probes whose influence boxes overlap its world bounds, through its transform; more than
// four make it search them all; unbounded draws and displaced materials overlap every box.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <vector>

#include "passes/draw_probes.hpp"

namespace prism::passes {
namespace {

// A unit cube's draw (object bounds [-0.5, 0.5]^3) placed by `world`.
Draw cubeDraw(const glm::mat4& world) {
  Draw draw{world, glm::vec3(world[3]), 0, 36, 0};
  draw.boundsMin = glm::vec3(-0.5f);
  draw.boundsMax = glm::vec3(0.5f);
  return draw;
}

LocalProbe probeIn(const glm::vec3& boxMin, const glm::vec3& boxMax) {
  LocalProbe probe;
  probe.influence = {boxMin, boxMax, 0.5f, 0.0f};
  return probe;
}

struct Fixture {
  std::vector<Draw> draws;
  std::vector<MaterialInfo> materials{MaterialInfo{}};
  LocalProbes local;

  std::vector<DrawProbeList> lists() const {
    SceneView view;
    view.draws = draws;
    view.materialInfo = materials;
    std::vector<uint32_t> all;
    for (uint32_t i = 0; i < draws.size(); ++i) all.push_back(i);
    return listDrawProbes(view, all, local, true);
  }
};

TEST(DrawProbes, ADrawListsTheProbesOverlappingItsWorldBoundsInTheFramesOrder) {
  Fixture f;
  f.local.probes = {probeIn({-4, -1, -1}, {-2, 1, 1}), probeIn({1.8f, -1, -1}, {4, 1, 1}),
                    probeIn({-1, -1, -1}, {1, 1, 1}), probeIn({10, 10, 10}, {11, 11, 11})};
  // At x = 2 the cube spans [1.5, 2.5]: probe 1 only (probe 2 ends at x = 1).
  f.draws.push_back(cubeDraw(glm::translate(glm::mat4(1.0f), {2.0f, 0.0f, 0.0f})));
  // Scaled 4x along x at the origin: [-2, 2] touches probe 0's face, overlaps 1 and 2.
  f.draws.push_back(cubeDraw(glm::scale(glm::mat4(1.0f), {4.0f, 1.0f, 1.0f})));
  // Rotated 90 degrees about y after that scale: its long side runs along z, clear of 0 and 1.
  f.draws.push_back(cubeDraw(glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 1, 0}) *
                             glm::scale(glm::mat4(1.0f), {4.0f, 1.0f, 1.0f})));
  // Far from all.
  f.draws.push_back(cubeDraw(glm::translate(glm::mat4(1.0f), {0.0f, -20.0f, 0.0f})));
  const std::vector<DrawProbeList> lists = f.lists();
  ASSERT_EQ(lists[0].count, 1u);
  EXPECT_EQ(lists[0].probe(0), 1u);
  ASSERT_EQ(lists[1].count, 3u);
  EXPECT_EQ(lists[1].probe(0), 0u);
  EXPECT_EQ(lists[1].probe(1), 1u);
  EXPECT_EQ(lists[1].probe(2), 2u);
  ASSERT_EQ(lists[2].count, 1u);
  EXPECT_EQ(lists[2].probe(0), 2u);
  EXPECT_EQ(lists[3].count, 0u) << "a draw that no box overlaps reads the global probe alone";
}

TEST(DrawProbes, MoreThanFourOverlappingMakeTheDrawSearchThemAll) {
  Fixture f;
  for (int i = 0; i < 4; ++i) f.local.probes.push_back(probeIn({-1, -1, -1}, {1, 1, 1}));
  f.draws.push_back(cubeDraw(glm::mat4(1.0f)));
  ASSERT_EQ(f.lists()[0].count, 4u);
  f.local.probes.push_back(probeIn({0, 0, 0}, {2, 2, 2}));
  EXPECT_EQ(f.lists()[0].count, kSearchEveryProbe);
}

TEST(DrawProbes, UnboundedDrawsAndDisplacedMaterialsOverlapEveryBox) {
  Fixture f;
  f.local.probes = {probeIn({10, 10, 10}, {11, 11, 11})};
  Draw unbounded{glm::mat4(1.0f), glm::vec3(0.0f), 0, 36, 0};  // bounds left at their default
  f.draws = {unbounded, cubeDraw(glm::mat4(1.0f))};
  std::vector<DrawProbeList> lists = f.lists();
  EXPECT_EQ(lists[0].count, 1u) << "a draw without bounds may be anywhere";
  EXPECT_EQ(lists[1].count, 0u);
  f.materials[0].displacement = Displacement::Tessellation;
  lists = f.lists();
  EXPECT_EQ(lists[1].count, 1u) << "displacement moves a surface past its vertices' bounds";
}

TEST(DrawProbes, AFrameWithoutLocalProbesListsNone) {
  Fixture f;
  f.local.probes = {probeIn({-1, -1, -1}, {1, 1, 1})};
  f.draws.push_back(cubeDraw(glm::mat4(1.0f)));
  SceneView view;
  view.draws = f.draws;
  view.materialInfo = f.materials;
  EXPECT_EQ(listDrawProbes(view, {0}, f.local, false)[0].count, 0u);
}

}  // namespace
}  // namespace prism::passes
