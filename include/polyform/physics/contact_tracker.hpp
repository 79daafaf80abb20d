#pragma once
// Robot-robot and robot-obstacle contacts read from Bullet's contact manifolds after each
// physics step, reported once when they begin. Ground contacts (wheels, caster) are support,
// not collisions, and are ignored. A contact ends after it has been absent for `release`
// seconds, so a sustained push that flickers between steps is one contact, not many.
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

class btCollisionDispatcher;

namespace polyform {

struct ContactOnset {
  double time = 0.0;       ///< s, end of the physics step where it was first seen
  int robot = 0;           ///< robot id (the lower one for robot-robot contacts)
  bool with_robot = true;  ///< false: with an obstacle
  int other = 0;           ///< the other robot's id, or the obstacle index
};

class ContactTracker {
 public:
  explicit ContactTracker(double release = 0.1) : release_(release) {}

  /// Scans the manifolds after a step that ended at `time`.
  void update(const btCollisionDispatcher& dispatcher, double time);
  /// Moves the onsets seen since the last call to `out`, oldest first.
  void drain(std::vector<ContactOnset>& out);
  [[nodiscard]] std::size_t active() const { return last_seen_.size(); }

 private:
  using Key = std::tuple<int, bool, int>;  // robot, with_robot, other
  double release_;
  std::map<Key, double> last_seen_;
  std::vector<ContactOnset> onsets_;
  std::vector<Key> touching_;
};

}  // namespace polyform
