#include "polyform/control/tracking_law.hpp"

#include <gtest/gtest.h>

namespace polyform {
namespace {

TEST(TrackingLaw, FeedforwardPlusPositionAndVelocityFeedback) {
  const Eigen::Vector2d a_d(0.5, -1.0);
  const Eigen::Vector2d q_d(10.0, 2.0), p_d(3.0, 0.0);
  const Eigen::Vector2d q(9.0, 2.5), p(2.0, 1.0);
  const auto u = tracking_acceleration(a_d, q_d, p_d, q, p, 4.0, 3.0);
  // 0.5 + 4 * 1 + 3 * 1 = 7.5;  -1 + 4 * (-0.5) + 3 * (-1) = -6.
  EXPECT_DOUBLE_EQ(u.x(), 7.5);
  EXPECT_DOUBLE_EQ(u.y(), -6.0);
  // On the reference the command is the reference's own acceleration.
  EXPECT_EQ(tracking_acceleration(a_d, q_d, p_d, q_d, p_d, 4.0, 3.0), a_d);
}

}  // namespace
}  // namespace polyform
