#include "polyform/control/acceleration_cap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polyform {
namespace {

TEST(AccelerationCap, LimitsByHandForTheDefaultVehicle) {
  const DriveModel drive;        // r 0.35, b 0.65, M_e 360, m_d 90, tau_max 350
  const TractionModel traction;  // mu 0.9, h 0.35, d 0.26, c 1.1, b 0.65
  const auto lim = acceleration_limits(drive, traction, 0.75);
  // 2 * 350 / (0.35 * sqrt(360^2 + (90/0.65)^2)) = 700 / (0.35 * 385.71) = 5.185
  EXPECT_NEAR(lim.torque, 700.0 / (0.35 * std::hypot(360.0, 90.0 / 0.65)), 1e-12);
  EXPECT_NEAR(lim.torque, 5.185, 1e-3);
  // 0.9 * 9.81 * 0.84 / (1.1 + 0.315) = 5.241
  EXPECT_NEAR(lim.traction, 0.9 * 9.81 * 0.84 / 1.415, 1e-12);
  EXPECT_NEAR(lim.tip_forward, 9.81 * 0.26 / 0.35, 1e-12);
  EXPECT_NEAR(lim.tip_sideways, 9.81 * (0.65 * 0.84 / std::hypot(0.65, 1.1)) / 0.35, 1e-12);
  EXPECT_NEAR(lim.cap, 0.75 * lim.torque, 1e-12);  // the motors are the tightest limit here
}

TEST(AccelerationCap, TheTightestLimitWins) {
  DriveModel drive;
  drive.tau_max = 5000.0;
  TractionModel slippery;
  slippery.mu = 0.2;
  const auto lim = acceleration_limits(drive, slippery, 1.0);
  EXPECT_DOUBLE_EQ(lim.cap, lim.traction);
  EXPECT_LT(lim.traction, 0.2 * 9.81);
}

TEST(AccelerationCap, ScalesLongCommandsKeepingDirection) {
  const Eigen::Vector2d u(30.0, -40.0);
  const auto c = cap_acceleration(u, 5.0);
  EXPECT_NEAR(c.norm(), 5.0, 1e-12);
  EXPECT_NEAR(c.normalized().dot(u.normalized()), 1.0, 1e-12);
  const Eigen::Vector2d small(1.0, 2.0);
  EXPECT_EQ(cap_acceleration(small, 5.0), small);
}

}  // namespace
}  // namespace polyform
