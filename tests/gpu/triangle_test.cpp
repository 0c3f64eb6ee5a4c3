// A triangle drawn with dynamic rendering: matches its golden image, and every pixel
// agrees with the analytic coverage of the triangle's edges.
#include <algorithm>
#include <cmath>

#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "prism/passes/debug_triangle.hpp"

namespace prism {
namespace {

class Triangle : public test::GpuTest {};

constexpr uint32_t kWidth = 96, kHeight = 64;
constexpr auto kClear = passes::kSmokeClear;
constexpr auto kCorners = passes::kSmokeCorners;

struct Point {
  double x, y;
};

Point toPixels(const std::array<float, 2>& clip) {  // Vulkan viewport: +y is down the image
  return {(clip[0] + 1.0) * 0.5 * kWidth, (clip[1] + 1.0) * 0.5 * kHeight};
}

// Signed distance in pixels from p to edge a->b, positive on the triangle's side.
double edgeDistance(Point a, Point b, Point opposite, Point p) {
  const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  const double side = (b.x - a.x) * (opposite.y - a.y) - (b.y - a.y) * (opposite.x - a.x);
  return std::copysign(1.0, side) * cross / std::hypot(b.x - a.x, b.y - a.y);
}

TEST_F(Triangle, MatchesGolden) {
  auto image = passes::drawDebugTriangle(context(), {kWidth, kHeight});
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_TRUE(test::matchesGolden(*image, "triangle"));
}

TEST_F(Triangle, CoverageMatchesTheEdgeFunctions) {
  auto image = passes::drawDebugTriangle(context(), {kWidth, kHeight});
  ASSERT_TRUE(image.ok()) << image.error().message;
  const Point a = toPixels(kCorners.corners[0]), b = toPixels(kCorners.corners[1]),
              c = toPixels(kCorners.corners[2]);
  auto isClear = [&](const float* pixel) {
    for (int i = 0; i < 4; ++i) {
      if (std::abs(pixel[i] - std::round(kClear[i] * 255.0f) / 255.0f) > 1e-6f) return false;
    }
    return true;
  };
  uint32_t inside = 0, outside = 0, wrong = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const Point center{x + 0.5, y + 0.5};
      const double distance = std::min(
          {edgeDistance(a, b, c, center), edgeDistance(b, c, a, center), edgeDistance(c, a, b, center)});
      if (std::abs(distance) < 0.01) continue;  // on an edge: the fill rule decides
      const bool covered = distance > 0;
      (covered ? inside : outside)++;
      if (covered == isClear(image->at(x, y)) && ++wrong <= 5) {
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") is " << (covered ? "inside" : "outside")
                      << " (edge distance " << distance << ") but "
                      << (covered ? "was not drawn" : "was drawn");
      }
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(outside, 1000u);

  // At the centroid the three corner colours mix equally: (1 + 0.1 + 0.1) / 3 = 0.4.
  const Point centroid{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
  const float* pixel = image->at(uint32_t(centroid.x), uint32_t(centroid.y));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pixel[i], 0.4f, 0.03f) << "channel " << i;
}

}  // namespace
}  // namespace prism
