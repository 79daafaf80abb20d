#pragma once
// A Bullet dynamics world (double precision, z up): a ground plane, gravity, static cylinder
// obstacles and a fixed step. Deterministic on any number of threads (WorldOptions::threads):
// stepSimulation(dt, 0), one solver per thread, no sleeping bodies, no random solver order.
#include <functional>
#include <memory>
#include <vector>

#include "polyform/geometry/cylinder.hpp"
#include "polyform/physics/island_world.hpp"
#include "polyform/physics/worker_pool.hpp"
#include "polyform/physics/world_options.hpp"
#include "polyform/physics/world_spec.hpp"

class btBroadphaseInterface;
struct btCollisionAlgorithmCreateFunc;
class btCollisionDispatcher;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;

namespace polyform {

class BulletWorld {
 public:
  /// Builds the world `spec` describes and keeps `spec` (spec()); throws std::invalid_argument
  /// for a value out of range.
  explicit BulletWorld(const WorldSpec& spec, const WorldOptions& options = {});
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// A static vertical cylinder standing on the ground, tagged as obstacle `index`.
  void add_obstacle(const Cylinder& obstacle, int index);
  /// One fixed step of 1 / rate_hz.
  void step();

  [[nodiscard]] double time_step() const { return time_step_; }
  [[nodiscard]] double time() const { return static_cast<double>(steps_) * time_step_; }
  [[nodiscard]] long steps() const { return steps_; }
  /// The spec the world was built from (the bodies read their options from it).
  [[nodiscard]] const WorldSpec& spec() const { return spec_; }
  [[nodiscard]] const WorldOptions& options() const { return options_; }

  [[nodiscard]] btDiscreteDynamicsWorld& dynamics() { return *world_; }
  [[nodiscard]] const btDiscreteDynamicsWorld& dynamics() const { return *world_; }
  [[nodiscard]] const btCollisionDispatcher& dispatcher() const { return *dispatcher_; }

  /// Calls body(begin, end) over [0, count) in chunks: on the world's threads when it has several
  /// (WorldOptions::threads) and count is large (from 256 items), else on the caller in one call. For
  /// work between steps over independent items (one robot's control), which must touch nothing
  /// shared but what they only read.
  void for_each_chunk(int count, const std::function<void(int, int)>& body);

  /// Takes every joint and moving body out of the world at once, in O(bodies + pairs), for an
  /// owner about to destroy them all: removed one by one, each body would scan all of the world's
  /// pairs twice (O(bodies x pairs) in all: seconds at 10,000 robots). The bodies' owners then
  /// find them out of the world (no broadphase handle) and leave them be. The world stays usable.
  void remove_all_bodies();

  /// The physics step's phases (IslandWorld::Phases) from now on, or nullptr when the world
  /// is Bullet's own (WorldOptions::Islands::Bullet), which has none.
  void time_phases(bool on);
  [[nodiscard]] const IslandWorld::Phases* phases() const;

 private:
  WorldSpec spec_;
  WorldOptions options_;
  double time_step_;
  long steps_ = 0;
  std::unique_ptr<WorkerPool> pool_;  // outlives the dispatcher and the world that use it
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  // A sphere on the ground plane, both ways round (GroundContact::Single); outlive the dispatcher.
  std::unique_ptr<btCollisionAlgorithmCreateFunc> sphere_on_plane_;
  std::unique_ptr<btCollisionAlgorithmCreateFunc> plane_under_sphere_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  IslandWorld* island_world_ = nullptr;  // world_ when it is one
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies_;
};

}  // namespace polyform
