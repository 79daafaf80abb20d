#include "polyform/sensing/perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "polyform/sensing/draws.hpp"

namespace polyform {
namespace {

// Messages searched back for the newest one received (a longer run of losses leaves the
// velocity unknown: zero).
constexpr long kMessageWindow = 64;

// Steps per period of `rate_hz` (at least one; 0 Hz: every step).
long period_steps(double rate_hz, double dt) {
  return rate_hz > 0.0 ? std::max(1L, static_cast<long>(std::ceil(1.0 / (rate_hz * dt) - 1e-9))) : 1;
}

// The newest tick of a clock at `rate_hz` at or before `step` (-1: none).
long tick_at(long step, double rate_hz, double dt) {
  if (step < 0) return -1;
  if (!(rate_hz > 0.0)) return step;
  return static_cast<long>(std::floor(static_cast<double>(step) * dt * rate_hz + 1e-9));
}

// The control step of tick `k` of a clock at `rate_hz`.
long step_of(long k, double rate_hz, double dt) {
  if (!(rate_hz > 0.0)) return k;
  return static_cast<long>(std::floor(static_cast<double>(k) / (rate_hz * dt) + 1e-9));
}

long steps_of(double seconds, double dt) { return static_cast<long>(std::floor(seconds / dt + 1e-9)); }

}  // namespace

Perception::Perception(const SensingSpec& spec, double reach, double dt)
    : spec_(spec),
      reach_(spec.range_bearing.max_range > 0.0 ? spec.range_bearing.max_range : reach),
      dt_(dt),
      latency_steps_(steps_of(spec.range_bearing.latency, dt)),
      message_latency_steps_(steps_of(spec.communication.latency, dt)),
      seed_(spec.seed) {
  if (!(reach_ > 0.0) || !(dt_ > 0.0)) throw std::invalid_argument("perception: reach and dt must be > 0");
  const long sensor = latency_steps_ + (spec.difference_readings + 1) * period_steps(spec.range_bearing.rate_hz, dt);
  const long messages = message_latency_steps_ + (kMessageWindow + 1) * period_steps(spec.communication.rate_hz, dt);
  history_steps_ = static_cast<std::size_t>(std::max(sensor, messages) + 2);
}

void Perception::record(long step, const std::vector<RobotState>& truth) {
  if (step == newest_ && !history_.empty()) {  // the same step again (a failure between steps)
    history_.back() = truth;                   // the readings taken stand; a robot failed since is left out of views
    return;
  }
  if (step != newest_ + 1) throw std::invalid_argument("perception: steps must be recorded in order");
  newest_ = step;
  history_.push_back(truth);
  while (history_.size() > history_steps_) history_.pop_front();
}

const std::vector<RobotState>* Perception::truth_at(long step) const {
  const long oldest = newest_ - static_cast<long>(history_.size()) + 1;
  if (step < oldest || step > newest_) return nullptr;
  return &history_[static_cast<std::size_t>(step - oldest)];
}

long Perception::reading_tick(long step) const {
  return tick_at(step - latency_steps_, spec_.range_bearing.rate_hz, dt_);
}

long Perception::reading_step(long tick) const { return step_of(tick, spec_.range_bearing.rate_hz, dt_); }

std::optional<Perception::Sight> Perception::sight(const RobotState& me, const RobotState& other) const {
  if (!other.active) return std::nullopt;
  const Eigen::Vector2d rel = other.q - me.q;
  const double range = rel.norm();
  if (!(range < reach_)) return std::nullopt;
  const double bearing = std::remainder(std::atan2(rel.y(), rel.x()) - me.theta, 2.0 * std::numbers::pi);
  if (std::abs(bearing) > 0.5 * spec_.range_bearing.field_of_view) return std::nullopt;
  return Sight{range, bearing};
}

std::optional<Eigen::Vector2d> Perception::measure(const RobotState& me, const Sight& sight, int observer, int target,
                                                   long tick) const {
  const SensingSpec::RangeBearing& rb = spec_.range_bearing;
  const auto o = static_cast<std::uint64_t>(observer);
  const auto t = static_cast<std::uint64_t>(target);
  const auto k = static_cast<std::uint64_t>(tick);
  if (rb.detection_probability < 1.0 && draw_uniform(seed_, DrawKind::Detection, o, t, k) >= rb.detection_probability)
    return std::nullopt;
  const double sigma_r = std::hypot(rb.range_noise, rb.range_noise_fraction * sight.range);
  const double r = sight.range + (sigma_r > 0.0 ? sigma_r * draw_normal(seed_, DrawKind::Range, o, t, k) : 0.0);
  const double b = sight.bearing +
                   (rb.bearing_noise > 0.0 ? rb.bearing_noise * draw_normal(seed_, DrawKind::Bearing, o, t, k) : 0.0);
  return me.q + r * Eigen::Vector2d(std::cos(me.theta + b), std::sin(me.theta + b));
}

std::optional<Eigen::Vector2d> Perception::reading(int observer, int target, long tick) const {
  if (tick < 0 || observer == target) return std::nullopt;
  const std::vector<RobotState>* truth = truth_at(reading_step(tick));
  if (truth == nullptr) return std::nullopt;
  const auto i = static_cast<std::size_t>(observer);
  const auto j = static_cast<std::size_t>(target);
  if (i >= truth->size() || j >= truth->size()) return std::nullopt;
  const auto in_view = sight((*truth)[i], (*truth)[j]);
  if (!in_view) return std::nullopt;
  return measure((*truth)[i], *in_view, observer, target, tick);
}

void Perception::take_readings(long tick) {
  readings_tick_ = tick;
  velocities_clock_ = std::numeric_limits<long>::min();
  const std::vector<RobotState>* truth = truth_at(reading_step(tick));
  positions_.clear();
  if (truth != nullptr) {
    for (const RobotState& r : *truth) positions_.push_back(r.q);
  }
  find_neighbours(positions_, reach_, candidates_);
  seen_offset_.assign(positions_.size() + 1, 0);
  seen_.clear();
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    seen_offset_[i] = static_cast<int>(seen_.size());
    const RobotState& me = (*truth)[i];
    if (!me.active) continue;
    for (const int j : candidates_.of(static_cast<int>(i))) {
      const RobotState& other = (*truth)[static_cast<std::size_t>(j)];
      const auto in_view = sight(me, other);
      if (!in_view) continue;
      ++stats_.readings;  // each reading counted once, at the tick it is taken
      const auto q = measure(me, *in_view, static_cast<int>(i), j, tick);
      if (!q) {
        ++stats_.missed;
        continue;
      }
      seen_.push_back({j, *q, other.p});
    }
  }
  seen_offset_.back() = static_cast<int>(seen_.size());
}

void Perception::refresh_velocities() {
  const long clock = spec_.velocities == SensingSpec::Velocities::Communicated
                         ? tick_at(newest_ - message_latency_steps_, spec_.communication.rate_hz, dt_)
                         : readings_tick_;
  if (clock == velocities_clock_) return;
  velocities_clock_ = clock;
  const std::vector<RobotState>* seen_at = truth_at(reading_step(readings_tick_));
  for (std::size_t i = 0; i + 1 < seen_offset_.size(); ++i) {
    for (int e = seen_offset_[i]; e < seen_offset_[i + 1]; ++e) {
      Seen& s = seen_[static_cast<std::size_t>(e)];
      s.p = velocity_of(static_cast<int>(i), s.target, readings_tick_, s.q,
                        (*seen_at)[static_cast<std::size_t>(s.target)]);
    }
  }
}

Eigen::Vector2d Perception::communicated_velocity(int observer, int target) const {
  const SensingSpec::Communication& c = spec_.communication;
  const long newest = tick_at(newest_ - message_latency_steps_, c.rate_hz, dt_);
  for (long k = newest; k >= 0 && k > newest - kMessageWindow; --k) {
    const std::vector<RobotState>* truth = truth_at(step_of(k, c.rate_hz, dt_));
    if (truth == nullptr) break;
    const auto i = static_cast<std::size_t>(observer);
    const auto j = static_cast<std::size_t>(target);
    if (i >= truth->size() || j >= truth->size() || !(*truth)[j].active) continue;
    if (c.range > 0.0 && !(((*truth)[j].q - (*truth)[i].q).norm() <= c.range)) continue;
    if (c.loss_probability > 0.0 &&
        draw_uniform(seed_, DrawKind::Message, static_cast<std::uint64_t>(observer), static_cast<std::uint64_t>(target),
                     static_cast<std::uint64_t>(k)) < c.loss_probability)
      continue;
    return (*truth)[j].p;
  }
  return Eigen::Vector2d::Zero();  // nothing received yet: unknown
}

Eigen::Vector2d Perception::differenced_velocity(int observer, int target, long tick,
                                                 const Eigen::Vector2d& now) const {
  // The longest span up to difference_readings back with a reading at its start.
  for (long back = spec_.difference_readings; back >= 1; --back) {
    if (const auto then = reading(observer, target, tick - back)) {
      const long steps = reading_step(tick) - reading_step(tick - back);
      return (now - *then) / (static_cast<double>(steps) * dt_);
    }
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d Perception::velocity_of(int observer, int target, long tick, const Eigen::Vector2d& q,
                                        const RobotState& seen) const {
  switch (spec_.velocities) {
    case SensingSpec::Velocities::Ideal: return seen.p;
    case SensingSpec::Velocities::Communicated: return communicated_velocity(observer, target);
    case SensingSpec::Velocities::Differenced: return differenced_velocity(observer, target, tick, q);
  }
  return Eigen::Vector2d::Zero();
}

void Perception::view(int id, RobotView& out) {
  out.agents.clear();
  out.ids.clear();
  const std::vector<RobotState>* now = truth_at(newest_);
  if (now == nullptr) throw std::logic_error("perception: nothing recorded yet");
  const RobotState& me = now->at(static_cast<std::size_t>(id));
  out.agents.push_back({me.q, me.p});
  out.ids.push_back(id);
  const long tick = reading_tick(newest_);
  if (tick < 0) return;  // the first reading has not arrived yet
  if (tick != readings_tick_) take_readings(tick);
  refresh_velocities();
  if (static_cast<std::size_t>(id) + 1 >= seen_offset_.size()) return;  // not there at the reading
  // A reading is this old when it is used: the latency and the time it has been held.
  const double age = spec_.range_bearing.predict ? static_cast<double>(newest_ - reading_step(tick)) * dt_ : 0.0;
  for (int e = seen_offset_[static_cast<std::size_t>(id)]; e < seen_offset_[static_cast<std::size_t>(id) + 1]; ++e) {
    const Seen& s = seen_[static_cast<std::size_t>(e)];
    const RobotState& truth = now->at(static_cast<std::size_t>(s.target));
    if (!truth.active) continue;  // failed since: a circle of the law's
    const Eigen::Vector2d q = s.q + s.p * age;
    out.agents.push_back({q, s.p});
    out.ids.push_back(s.target);
    const double err = (q - truth.q).norm();
    stats_.position_error_max = std::max(stats_.position_error_max, err);
    stats_.velocity_error_max = std::max(stats_.velocity_error_max, (s.p - truth.p).norm());
    stats_.position_error_sum2 += err * err;
    ++stats_.views;
  }
}

}  // namespace polyform
