#pragma once
// The sensing stage: what each robot perceives of the others, from the robots' true states as
// the plant reports them. A range-and-bearing sensor reads the robots in range and in view at
// its own rate, each reading noisy, possibly missed and used `latency` later; the neighbours'
// velocities are exact at the reading's time, received from their broadcasts (latency, loss,
// range), or differenced from the readings. Every draw is a pure function of the seed, the
// observer, the target and the tick (sensing/draws.hpp). A robot knows its own state exactly.
#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/agents.hpp"
#include "polyform/formation/neighbours.hpp"
#include "polyform/models/plant.hpp"

namespace polyform {

/// What one robot believes at a step: itself first, then the neighbours it perceives.
struct RobotView {
  std::vector<Agent> agents;  ///< [0] itself (exact), then each perceived neighbour
  std::vector<int> ids;       ///< the robot id of each
};

/// Running figures of what the robots perceived, against the truth at the step of use.
struct PerceptionStats {
  long readings = 0;                 ///< neighbours in range and in view at a reading
  long missed = 0;                   ///< of those, not detected
  double position_error_max = 0.0;   ///< m, largest |perceived q - true q| at the step of use
  double velocity_error_max = 0.0;   ///< m/s, the same for the velocities
  double position_error_sum2 = 0.0;  ///< m^2, for the RMS
  long views = 0;                    ///< neighbour entries the errors were taken over
};

class Perception {
 public:
  /// `reach` (m): how far the sensor sees when range_bearing.max_range is 0 (the law's reach);
  /// `dt` (s): the control step, the clock of every reading and message.
  Perception(const SensingSpec& spec, double reach, double dt);

  /// The robots' true states after `step` control steps; called once per step, in order (the
  /// same step again replaces it: a failure between steps).
  void record(long step, const std::vector<RobotState>& truth);
  /// Robot `id`'s view at the newest recorded step (it must be active).
  void view(int id, RobotView& out);

  /// A reading by `observer` of `target` at sensor tick `tick`: where it saw it, or none (out of
  /// range or view, not detected, not there). Counts nothing.
  [[nodiscard]] std::optional<Eigen::Vector2d> reading(int observer, int target, long tick) const;
  /// The newest sensor tick whose reading may be used at `step` (-1: none yet).
  [[nodiscard]] long reading_tick(long step) const;
  /// The control step a sensor tick reads the truth at.
  [[nodiscard]] long reading_step(long tick) const;

  [[nodiscard]] const PerceptionStats& stats() const { return stats_; }
  [[nodiscard]] double reach() const { return reach_; }

 private:
  struct Sight {
    double range = 0.0;    // m
    double bearing = 0.0;  // rad, from the observer's heading
  };
  // `other` as `me` sees it if it is active, in range and in view.
  [[nodiscard]] std::optional<Sight> sight(const RobotState& me, const RobotState& other) const;
  // The reading of what is in sight: detected or not, with its noise (the draws of the tick).
  [[nodiscard]] std::optional<Eigen::Vector2d> measure(const RobotState& me, const Sight& sight, int observer,
                                                       int target, long tick) const;
  [[nodiscard]] const std::vector<RobotState>* truth_at(long step) const;
  [[nodiscard]] Eigen::Vector2d velocity_of(int observer, int target, long tick, const Eigen::Vector2d& q,
                                            const RobotState& seen) const;
  [[nodiscard]] Eigen::Vector2d communicated_velocity(int observer, int target) const;
  [[nodiscard]] Eigen::Vector2d differenced_velocity(int observer, int target, long tick,
                                                     const Eigen::Vector2d& now) const;
  // The readings of sensor tick `tick`, taken once: each robot's, by target (seen_).
  void take_readings(long tick);
  // The velocities of the readings for the step newest_ (they change with the messages' clock).
  void refresh_velocities();

  SensingSpec spec_;
  double reach_;
  double dt_;
  long latency_steps_;
  long message_latency_steps_;
  std::uint64_t seed_;
  std::deque<std::vector<RobotState>> history_;  // the truth of steps newest_ - size + 1 ... newest_
  std::size_t history_steps_;
  long newest_ = -1;
  long readings_tick_ = -1;  // the sensor tick seen_ holds
  // The message tick (or reading tick) the velocities in seen_ are of; none yet at first.
  long velocities_clock_ = std::numeric_limits<long>::min();
  std::vector<Eigen::Vector2d> positions_;
  NeighbourLists candidates_;  // at the reading step of readings_tick_, within reach
  struct Seen {
    int target = 0;
    Eigen::Vector2d q = Eigen::Vector2d::Zero();  // where the reading put it
    Eigen::Vector2d p = Eigen::Vector2d::Zero();  // its velocity as known now
  };
  std::vector<int> seen_offset_;  // robot i's readings: seen_[seen_offset_[i] .. seen_offset_[i + 1])
  std::vector<Seen> seen_;
  PerceptionStats stats_;
};

}  // namespace polyform
