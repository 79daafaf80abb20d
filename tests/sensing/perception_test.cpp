// The sensing stage's readings against the truth they are taken of: the noise models' sample
// mean and spread, latency exact on the sensor's clock, the rate's hold, the miss rate, the
// field of view and range, the velocities (communicated with latency and loss, differenced),
// and the same draws from the same seed.
#include "polyform/sensing/perception.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "polyform/sensing/draws.hpp"

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;

// Robot 0 at the origin facing +x, robot 1 at `target` moving at `v`, at step s.
std::vector<RobotState> two(long s, const Eigen::Vector2d& target, const Eigen::Vector2d& v = Eigen::Vector2d::Zero()) {
  std::vector<RobotState> r(2);
  r[0].theta = 0.0;
  r[1].q = target + v * (static_cast<double>(s) * kDt);
  r[1].p = v;
  return r;
}

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.sd += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(x.size() - 1));
  return m;
}

TEST(Perception, RangeAndBearingNoiseHaveTheirMeanAndSpread) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.range_noise = 0.1;
  spec.range_bearing.range_noise_fraction = 0.02;  // at 10 m: 0.2, in quadrature 0.2236
  spec.range_bearing.bearing_noise = 0.03;
  Perception p(spec, 25.0, kDt);
  const Eigen::Vector2d target(10.0, 0.0);
  constexpr long kSteps = 4000;
  std::vector<double> range;
  std::vector<double> bearing;
  for (long s = 0; s < kSteps; ++s) {
    p.record(s, two(s, target));
    const auto q = p.reading(0, 1, p.reading_tick(s));
    ASSERT_TRUE(q.has_value());
    range.push_back(q->norm());
    bearing.push_back(std::atan2(q->y(), q->x()));
  }
  const Moments r = moments(range);
  const Moments b = moments(bearing);
  const double sigma_r = std::hypot(0.1, 0.02 * 10.0);
  // Means within 4 standard errors, spreads within 6 % (about 4 standard errors at n = 4000).
  EXPECT_NEAR(r.mean, 10.0, 4.0 * sigma_r / std::sqrt(kSteps));
  EXPECT_NEAR(r.sd / sigma_r, 1.0, 0.06);
  EXPECT_NEAR(b.mean, 0.0, 4.0 * 0.03 / std::sqrt(kSteps));
  EXPECT_NEAR(b.sd / 0.03, 1.0, 0.06);
}

TEST(Perception, WhatIsSeenAtTIsTheTruthAtTMinusTheLatency) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.latency = 0.1;  // 6 control steps
  Perception p(spec, 25.0, kDt);
  const Eigen::Vector2d v(1.5, -0.5);
  RobotView view;
  for (long s = 0; s < 120; ++s) {
    p.record(s, two(s, Eigen::Vector2d(5.0, 2.0), v));
    p.view(0, view);
    if (s < 6) {
      EXPECT_EQ(view.agents.size(), 1U) << "nothing read yet at step " << s;
      continue;
    }
    ASSERT_EQ(view.agents.size(), 2U);
    const Eigen::Vector2d then = two(s - 6, Eigen::Vector2d(5.0, 2.0), v)[1].q;
    EXPECT_NEAR((view.agents[1].q - then).norm(), 0.0, 1e-12) << "step " << s;
    EXPECT_EQ(view.agents[1].p, v);  // ideal velocities: exact at the reading's time
  }
}

TEST(Perception, PredictionMovesAReadingOnByItsAge) {
  // 10 Hz readings used 0.1 s late, moved on by their age at the neighbour's velocity: a
  // neighbour moving straight is where it is now.
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.rate_hz = 10.0;
  spec.range_bearing.latency = 0.1;
  spec.range_bearing.predict = true;
  Perception p(spec, 25.0, kDt);
  const Eigen::Vector2d v(1.5, -0.5);
  RobotView view;
  for (long s = 0; s < 90; ++s) {
    p.record(s, two(s, Eigen::Vector2d(5.0, 2.0), v));
    p.view(0, view);
    if (s < 6) continue;
    ASSERT_EQ(view.agents.size(), 2U);
    EXPECT_NEAR((view.agents[1].q - two(s, Eigen::Vector2d(5.0, 2.0), v)[1].q).norm(), 0.0, 1e-12) << "step " << s;
  }
}

TEST(Perception, AReadingIsHeldUntilTheSensorsNextTick) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.rate_hz = 10.0;  // a reading every 6 control steps
  Perception p(spec, 25.0, kDt);
  RobotView view;
  for (long s = 0; s < 60; ++s) {
    p.record(s, two(s, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(1.0, 0.0)));
    p.view(0, view);
    ASSERT_EQ(view.agents.size(), 2U);
    const long read = (s / 6) * 6;  // the newest tick's step
    EXPECT_NEAR(view.agents[1].q.x(), 5.0 + static_cast<double>(read) * kDt, 1e-12) << "step " << s;
  }
}

TEST(Perception, MissesAtTheirRateAndCountsThem) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.detection_probability = 0.7;
  Perception p(spec, 25.0, kDt);
  RobotView view;
  long seen = 0;
  constexpr long kSteps = 5000;
  for (long s = 0; s < kSteps; ++s) {
    p.record(s, two(s, Eigen::Vector2d(5.0, 0.0)));
    p.view(0, view);
    seen += static_cast<long>(view.agents.size()) - 1;
  }
  const double rate = static_cast<double>(seen) / kSteps;
  EXPECT_NEAR(rate, 0.7, 4.0 * std::sqrt(0.7 * 0.3 / kSteps));
  // Both robots read each other at every tick; the stats count every reading.
  EXPECT_EQ(p.stats().readings, 2 * kSteps);
  EXPECT_NEAR(static_cast<double>(p.stats().missed) / (2 * kSteps), 0.3, 4.0 * std::sqrt(0.7 * 0.3 / (2 * kSteps)));
}

TEST(Perception, SeesOnlyWithinItsRangeAndFieldOfView) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.range_bearing.field_of_view = std::numbers::pi;  // the half plane ahead
  spec.range_bearing.max_range = 8.0;
  Perception p(spec, 25.0, kDt);
  std::vector<RobotState> r(4);
  r[1].q = {5.0, 1.0};   // ahead, in range
  r[2].q = {-5.0, 0.0};  // behind
  r[3].q = {9.0, 0.0};   // ahead, out of range (8 m)
  p.record(0, r);
  RobotView view;
  p.view(0, view);
  ASSERT_EQ(view.ids.size(), 2U);
  EXPECT_EQ(view.ids[1], 1);
  EXPECT_DOUBLE_EQ(p.reach(), 8.0);
}

TEST(Perception, CommunicatedVelocitiesArriveLateAndSomeAreLost) {
  SensingSpec spec;
  spec.velocities = SensingSpec::Velocities::Communicated;
  spec.communication.latency = 0.05;  // 3 steps
  spec.communication.loss_probability = 0.25;
  Perception p(spec, 25.0, kDt);
  RobotView view;
  long fresh = 0;
  constexpr long kSteps = 4000;
  for (long s = 0; s < kSteps; ++s) {
    std::vector<RobotState> r(2);
    r[1].q = {5.0, 0.0};
    r[1].p = {static_cast<double>(s), 0.0};  // the velocity names the step it was sent at
    p.record(s, r);
    p.view(0, view);
    ASSERT_EQ(view.agents.size(), 2U);
    const double sent = view.agents[1].p.x();
    if (s < 3) {
      EXPECT_EQ(sent, 0.0);  // nothing received yet
      continue;
    }
    EXPECT_LE(sent, static_cast<double>(s - 3));  // never newer than the latency allows
    if (sent == static_cast<double>(s - 3)) ++fresh;
  }
  EXPECT_NEAR(static_cast<double>(fresh) / (kSteps - 3), 0.75, 4.0 * std::sqrt(0.75 * 0.25 / kSteps));
}

TEST(Perception, DifferencedVelocitiesOfACleanReadingAreExact) {
  SensingSpec spec;
  spec.neighbours = SensingSpec::Neighbours::RangeBearing;
  spec.velocities = SensingSpec::Velocities::Differenced;
  spec.range_bearing.rate_hz = 10.0;
  Perception p(spec, 25.0, kDt);
  const Eigen::Vector2d v(0.8, -0.3);
  RobotView view;
  for (long s = 0; s < 60; ++s) {
    p.record(s, two(s, Eigen::Vector2d(4.0, 1.0), v));
    p.view(0, view);
  }
  ASSERT_EQ(view.agents.size(), 2U);
  EXPECT_NEAR((view.agents[1].p - v).norm(), 0.0, 1e-9);
}

TEST(Perception, TheSameSeedGivesTheSameReadingsAndAnotherOthers) {
  auto readings = [](unsigned seed) {
    SensingSpec spec;
    spec.neighbours = SensingSpec::Neighbours::RangeBearing;
    spec.range_bearing.range_noise = 0.2;
    spec.range_bearing.detection_probability = 0.9;
    spec.seed = seed;
    Perception p(spec, 25.0, kDt);
    std::vector<double> out;
    for (long s = 0; s < 50; ++s) {
      p.record(s, two(s, Eigen::Vector2d(6.0, 3.0)));
      const auto q = p.reading(0, 1, p.reading_tick(s));
      out.push_back(q ? q->x() : -1.0);
    }
    return out;
  };
  EXPECT_EQ(readings(7), readings(7));
  EXPECT_NE(readings(7), readings(8));
}

TEST(Draws, AreUniformAndNormalOverManyCoordinates) {
  std::vector<double> u;
  std::vector<double> n;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    u.push_back(draw_uniform(3, DrawKind::Detection, k % 7, k / 7, k));
    n.push_back(draw_normal(3, DrawKind::Range, k % 7, k / 7, k));
  }
  const Moments mu = moments(u);
  const Moments mn = moments(n);
  EXPECT_NEAR(mu.mean, 0.5, 0.01);
  EXPECT_NEAR(mu.sd, std::sqrt(1.0 / 12.0), 0.01);
  EXPECT_NEAR(mn.mean, 0.0, 0.03);
  EXPECT_NEAR(mn.sd, 1.0, 0.03);
}

}  // namespace
}  // namespace polyform
