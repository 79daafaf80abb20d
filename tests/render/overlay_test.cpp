#include "polyform/render/overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polyform/render/colours.hpp"
#include "polyform/render/demo_scene.hpp"
#include "polyform/render/markers.hpp"
#include "polyform/render/renderer.hpp"

namespace polyform::render {
namespace {

bool overlap(const LabelPlacement& a, const LabelPlacement& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool inside(const LabelPlacement& box, int x, int y, int margin) {
  return x >= box.x - margin && x < box.x + box.width + margin && y >= box.y - margin &&
         y < box.y + box.height + margin;
}

View default_view(const SceneFrame& frame) { return make_view(frame, CameraOptions{}, 1280, 720); }

TEST(RobotLabels, EveryRobotOfASmallFormationIsLabelled) {
  const SceneFrame frame = make_demo_scene(6, 10.0);
  Font font("", 720 / 56);
  EXPECT_EQ(place_robot_labels(frame, default_view(frame), font).size(), 6U);
}

// A thousand robots seen whole: only labels that fit, none over another label or robot.
TEST(RobotLabels, ADenseSwarmGetsOnlyTheLabelsThatFit) {
  const SceneFrame frame = make_demo_scene(1000, 10.0);
  const View view = default_view(frame);
  Font font("", 720 / 56);
  const std::vector<LabelPlacement> labels = place_robot_labels(frame, view, font);
  EXPECT_GT(labels.size(), 5U);
  EXPECT_LT(labels.size(), 200U);
  for (std::size_t a = 0; a < labels.size(); ++a) {
    for (std::size_t b = a + 1; b < labels.size(); ++b) EXPECT_FALSE(overlap(labels[a], labels[b])) << a << " " << b;
  }
  for (const LabelPlacement& label : labels) {
    EXPECT_GE(label.x, 0);
    EXPECT_LE(label.x + label.width, view.width);
    for (std::size_t i = 0; i < frame.robots.size(); ++i) {
      if (i == label.robot) continue;
      const RobotView& r = frame.robots[i];
      const auto p = project(view, Eigen::Vector3d(r.x, r.y, r.body.wheels.radius + r.body.chassis.height));
      ASSERT_TRUE(p);
      EXPECT_FALSE(inside(label, static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())), 0))
          << "label of robot " << frame.robots[label.robot].id << " covers robot " << r.id;
    }
  }
}

TEST(RobotLabels, NoneUnderAReservedRectangle) {
  const SceneFrame frame = make_demo_scene(50, 10.0);
  const View view = default_view(frame);
  Font font("", 720 / 56);
  const PixelRect everything{0, 0, view.width, view.height};
  EXPECT_FALSE(place_robot_labels(frame, view, font).empty());
  EXPECT_TRUE(place_robot_labels(frame, view, font, {&everything, 1}).empty());
}

// In the rendered pixels: the labelled frame differs from the unlabelled one only inside the
// placed labels' boxes (halo included), so nothing smears between robots.
TEST(RobotLabels, RenderedLabelsStayInTheirBoxes) {
  const SceneFrame frame = make_demo_scene(1000, 10.0);
  RenderOptions o;
  o.hud = false;
  o.robot_labels = false;
  Renderer plain(o);
  const Image without = plain.render(frame);
  o.robot_labels = true;
  Renderer labelled(o);
  const Image with = labelled.render(frame);
  Font font(o.font, std::max(10, o.height / 56));  // the renderer's label font
  const std::vector<LabelPlacement> labels = place_robot_labels(frame, labelled.last_view(), font);
  ASSERT_FALSE(labels.empty());
  int changed = 0;
  int stray = 0;
  for (int y = 0; y < with.height; ++y) {
    for (int x = 0; x < with.width; ++x) {
      const Rgba a = with.at(x, y);
      const Rgba b = without.at(x, y);
      if (a.r == b.r && a.g == b.g && a.b == b.b) continue;
      ++changed;
      bool in_a_box = false;
      for (const LabelPlacement& l : labels) in_a_box = in_a_box || inside(l, x, y, 1);
      stray += in_a_box ? 0 : 1;
    }
  }
  EXPECT_GT(changed, 20 * static_cast<int>(labels.size()));
  EXPECT_EQ(stray, 0);
}

int pixels_near(const Image& image, Rgba c, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba p = image.at(x, y);
      n += (std::abs(p.r - c.r) + std::abs(p.g - c.g) + std::abs(p.b - c.b) <= tolerance) ? 1 : 0;
    }
  }
  return n;
}

// A robot framed 2 km wide in 200 px is a tenth of a pixel at true size; it is drawn
// kMinRobotPixels long, in its colour.
TEST(RobotMarkers, StayVisibleAtAFarZoom) {
  SceneFrame frame;
  RobotView r;
  r.body = demo_robot_body();
  frame.robots.push_back(r);
  RenderOptions o;
  o.width = 200;
  o.height = 200;
  o.hud = false;
  o.robot_labels = false;
  o.grid = false;
  o.camera.kind = CameraKind::TopDown;
  o.camera.framing = Box2{Eigen::Vector2d(-1000.0, -1000.0), Eigen::Vector2d(1000.0, 1000.0)};
  Renderer renderer(o);
  const Image& image = renderer.render(frame);
  const int lit = pixels_near(image, robot_colour(0), 60);
  // About kMinRobotPixels long by two thirds of that wide, less the heading plate.
  EXPECT_GE(lit, 12);
  EXPECT_LE(lit, static_cast<int>(kMinRobotPixels * kMinRobotPixels));
  EXPECT_DOUBLE_EQ(robot_draw_scale(r.body, 0.1), kMinRobotPixels / (1.2 * 0.1));
  EXPECT_DOUBLE_EQ(robot_draw_scale(r.body, 100.0), 1.0);  // near: true size
}

}  // namespace
}  // namespace polyform::render
