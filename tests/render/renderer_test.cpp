#include "polyform/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>

#include "polyform/render/colours.hpp"
#include "polyform/render/demo_scene.hpp"

namespace polyform::render {
namespace {

int colour_distance(Rgba a, Rgba b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }

// 200 x 200 px looking straight down on [-5, 5] m x [-5, 5] m: 20 px per metre, +y up the image.
RenderOptions top_down_options() {
  RenderOptions o;
  o.width = 200;
  o.height = 200;
  o.camera.kind = CameraKind::TopDown;
  o.camera.framing = Box2{Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0)};
  o.msaa_samples = 0;
  o.hud = false;
  o.robot_labels = false;
  return o;
}

// Pixel of a ground point in that view.
Rgba pixel_at(const Image& image, double x, double y) {
  return image.at(static_cast<int>((x + 5.0) * 20.0), static_cast<int>((5.0 - y) * 20.0));
}

SceneFrame known_scene(double theta, bool active) {
  SceneFrame f;
  RobotView r;
  r.id = 0;
  r.x = 1.0;
  r.y = 2.0;
  r.theta = theta;
  r.active = active;
  r.body = demo_robot_body();
  f.robots.push_back(r);
  f.obstacles.push_back(Cylinder{{-2.0, -2.0}, 1.0, 1.0});
  return f;
}

TEST(Renderer, KnownSceneHasExpectedColoursAtProjectedPositions) {
  Renderer renderer(top_down_options());
  const Image& image = renderer.render(known_scene(0.0, true));
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 200);
  const Rgba blue = robot_colour(0);
  // The chassis top, lit from above, behind the nose plate.
  EXPECT_LT(colour_distance(pixel_at(image, 0.8, 2.0), blue), 40) << "chassis";
  // Heading +x: the white nose plate is ahead of the axle, not behind it.
  const Rgba nose = pixel_at(image, 1.0 + 0.38, 2.0);
  EXPECT_GT(nose.r, 200);
  EXPECT_GT(nose.g, 200);
  EXPECT_LT(colour_distance(pixel_at(image, 1.0 - 0.38, 2.0), blue), 40) << "behind the axle";
  // The wheels (dark) at +-track/2 across the heading.
  const Rgba wheel = pixel_at(image, 1.0, 2.0 + 0.47);
  EXPECT_LT(wheel.r + wheel.g + wheel.b, 3 * 110);
  // The obstacle's top, and bare ground away from everything (not on a 1 m grid line).
  EXPECT_LT(colour_distance(pixel_at(image, -2.0, -2.0), Rgba{152, 131, 110, 255}), 40);
  const Rgba ground = pixel_at(image, 3.5, -3.5);
  EXPECT_LT(colour_distance(ground, Rgba{230, 232, 222, 255}), 25);
  // Not blank: many distinct colours.
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba c = image.at(x, y);
      colours.insert((static_cast<std::uint32_t>(c.r) << 16U) | (static_cast<std::uint32_t>(c.g) << 8U) | c.b);
    }
  }
  EXPECT_GT(colours.size(), 8U);
}

TEST(Renderer, HeadingTurnsTheBody) {
  Renderer renderer(top_down_options());
  const Image& image = renderer.render(known_scene(std::numbers::pi / 2.0, true));
  const Rgba nose = pixel_at(image, 1.0, 2.0 + 0.38);
  EXPECT_GT(nose.r, 200);
  EXPECT_GT(nose.g, 200);
  EXPECT_LT(colour_distance(pixel_at(image, 1.0, 2.0 - 0.38), robot_colour(0)), 40);
}

TEST(Renderer, FailedRobotIsGrey) {
  Renderer renderer(top_down_options());
  const Rgba c = pixel_at(renderer.render(known_scene(0.0, false)), 0.8, 2.0);
  EXPECT_LT(std::abs(c.r - c.g) + std::abs(c.g - c.b), 12) << int(c.r) << " " << int(c.g) << " " << int(c.b);
  EXPECT_GT(c.r, 90);
}

TEST(Renderer, PerspectiveProjectionMatchesTheDrawing) {
  RenderOptions o = top_down_options();
  o.camera = CameraOptions{};  // Follow: perspective from the south-west
  o.camera.follow_min_size = 4.0;
  Renderer renderer(o);
  SceneFrame f = known_scene(0.0, true);
  f.obstacles.clear();
  const Image& image = renderer.render(f);
  const RobotView& r = f.robots[0];
  // The top of the chassis, behind the nose plate.
  const double top =
      r.body.wheels.radius + 0.5 * r.body.chassis.height - 0.35 * r.body.wheels.radius + 0.5 * r.body.chassis.height;
  const auto p = project(renderer.last_view(), Eigen::Vector3d(r.x - 0.2, r.y, top));
  ASSERT_TRUE(p.has_value());
  const Rgba c = image.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  EXPECT_LT(colour_distance(c, robot_colour(0)), 60) << int(c.r) << " " << int(c.g) << " " << int(c.b);
  // Far from the robot: ground.
  const auto q = project(renderer.last_view(), Eigen::Vector3d(r.x + 1.27, r.y - 1.37, 0.0));
  ASSERT_TRUE(q.has_value());
  EXPECT_LT(colour_distance(image.at(static_cast<int>(q->x()), static_cast<int>(q->y())), Rgba{230, 232, 222, 255}),
            60);
}

TEST(Renderer, ProjectMatchesTheTopDownMapping) {
  Renderer renderer(top_down_options());
  (void)renderer.render(known_scene(0.0, true));
  const auto p = project(renderer.last_view(), Eigen::Vector3d(1.0, 2.0, 0.0));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 120.0, 1e-6);
  EXPECT_NEAR(p->y(), 60.0, 1e-6);
}

class RendererDeterminism : public ::testing::TestWithParam<int> {};

TEST_P(RendererDeterminism, SameFrameRendersIdenticalBytes) {
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.msaa_samples = GetParam();
  const SceneFrame frame = make_demo_scene(12, 3.0);
  Renderer a(o);
  const std::vector<std::uint8_t> first = a.render(frame).rgba;
  const std::vector<std::uint8_t> second = a.render(frame).rgba;
  EXPECT_EQ(first, second);
  Renderer b(o);
  EXPECT_EQ(first, b.render(frame).rgba);
  // And a different frame differs, so the comparison can fail.
  EXPECT_NE(first, b.render(make_demo_scene(12, 4.0)).rgba);
}

INSTANTIATE_TEST_SUITE_P(Msaa, RendererDeterminism, ::testing::Values(0, 4));

TEST(Renderer, HudDrawsTextInTheTopLeftCorner) {
  RenderOptions o = top_down_options();
  o.hud = true;
  Renderer renderer(o);
  SceneFrame f = known_scene(0.0, true);
  f.time = 12.5;
  const Image with_hud = renderer.render(f);
  int white = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 100; ++x) {
      const Rgba c = with_hud.at(x, y);
      white += (c.r > 240 && c.g > 240 && c.b > 240) ? 1 : 0;
    }
  }
  EXPECT_GT(white, 20);
}

TEST(Renderer, RejectsBadSize) {
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(Renderer{o}, std::runtime_error);
}

}  // namespace
}  // namespace polyform::render
