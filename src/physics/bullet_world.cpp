#include "polyform/physics/bullet_world.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "polyform/physics/body_tag.hpp"
#include "polyform/physics/ground_contact.hpp"
#include "polyform/physics/impulse_solver.hpp"
#include "polyform/physics/island_dispatcher.hpp"
#include "polyform/physics/island_world.hpp"

namespace polyform {
namespace {

// Below this many bodies (or pairs, or robots) a step or a loop is too short to share out: 256
// bodies take about 0.5 ms, a hand-over to the other threads some 10 to 50 us.
constexpr int kMinParallel = 256;
constexpr int kRobotChunk = 64;  // items per hand-out in for_each_chunk

std::unique_ptr<btRigidBody> make_static(btCollisionShape* shape, const btTransform& where, double friction,
                                         BodyKind kind, int id) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
  info.m_startWorldTransform = where;
  info.m_friction = friction;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(static_cast<int>(kind));
  body->setUserIndex2(id);
  return body;
}

}  // namespace

BulletWorld::BulletWorld(const WorldSpec& spec, const WorldOptions& options)
    : spec_(spec), options_(options), time_step_(1.0 / spec.rate_hz) {
  if (!(spec.rate_hz > 0.0) || !std::isfinite(spec.rate_hz)) throw std::invalid_argument("physics rate must be > 0");
  if (options.threads < 1) throw std::invalid_argument("physics threads must be >= 1");
  if (spec.friction_directions != 1 && spec.friction_directions != 2)
    throw std::invalid_argument("physics friction directions must be 1 or 2");
  if (!(spec.joint_erp > 0.0 && spec.joint_erp <= 1.0))
    throw std::invalid_argument("physics joint ERP must be in (0, 1]");
  if (!(spec.aabb_prediction >= 0.0 && std::isfinite(spec.aabb_prediction)))
    throw std::invalid_argument("physics AABB prediction must be >= 0");
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  auto broadphase = std::make_unique<btDbvtBroadphase>();
  // A moved body's tree box reaches this many half-extents ahead (Bullet's m_prediction), so the
  // tree is updated and searched for its new pairs every few steps instead of at every step.
  broadphase->m_prediction = spec.aabb_prediction;
  broadphase_ = std::move(broadphase);
  // One solver per thread (a solver keeps its working arrays between groups).
  const auto make_solver = [rows = options.solver_rows]() -> std::unique_ptr<btSequentialImpulseConstraintSolver> {
    if (rows == WorldOptions::SolverRows::Interleaved) return std::make_unique<ImpulseSolver>();
    return std::make_unique<btSequentialImpulseConstraintSolver>();
  };
  solver_ = make_solver();
  if (options.islands == WorldOptions::Islands::Bullet) {
    dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
    world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                       configuration_.get());
  } else {
    pool_ = std::make_unique<WorkerPool>(options.threads);
    dispatcher_ = std::make_unique<IslandDispatcher>(configuration_.get(), *pool_, kMinParallel);
    auto world = std::make_unique<IslandWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                               configuration_.get(), *pool_, kMinParallel, make_solver);
    island_world_ = world.get();
    world_ = std::move(world);
  }
  if (spec.ground_contact == WorldSpec::GroundContact::Single) {
    auto& config = *configuration_;
    sphere_on_plane_ = std::make_unique<GroundContact::CreateFunc>(
        config.getCollisionAlgorithmCreateFunc(SPHERE_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE), false);
    plane_under_sphere_ = std::make_unique<GroundContact::CreateFunc>(
        config.getCollisionAlgorithmCreateFunc(STATIC_PLANE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE), true);
    dispatcher_->registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, sphere_on_plane_.get());
    dispatcher_->registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE, plane_under_sphere_.get());
  }
  // Merged: one solver group for the whole world (no per-island scan, but another constraint
  // order than split islands, so other trajectories).
  world_->getSimulationIslandManager()->setSplitIslands(options.islands != WorldOptions::Islands::Merged);
  world_->setGravity(btVector3(0.0, 0.0, -spec.gravity));
  auto& info = world_->getSolverInfo();
  info.m_numIterations = spec.solver_iterations;
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;  // deterministic constraint order
  // One direction (Bullet's default) constrains each contact only along that step's slip, so
  // the other tangent is free for the step: a turning robot's wheels creep sideways.
  if (spec.friction_directions == 2) info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  // Joints; contacts use m_erp2 with split impulse (m_erp only past its penetration threshold).
  info.m_erp = spec.joint_erp;

  shapes_.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0));
  btTransform at;
  at.setIdentity();
  static_bodies_.push_back(make_static(shapes_.back().get(), at, spec.ground_friction, BodyKind::Ground, 0));
  world_->addRigidBody(static_bodies_.back().get());
}

BulletWorld::~BulletWorld() {
  for (auto it = static_bodies_.rbegin(); it != static_bodies_.rend(); ++it) world_->removeRigidBody(it->get());
}

void BulletWorld::add_obstacle(const Cylinder& obstacle, int index) {
  const double r = obstacle.radius;
  const double half_h = 0.5 * obstacle.height;
  shapes_.push_back(std::make_unique<btCylinderShapeZ>(btVector3(r, r, half_h)));
  btTransform at;
  at.setIdentity();
  at.setOrigin(btVector3(obstacle.centre.x(), obstacle.centre.y(), half_h));
  // Obstacles take the ground's friction coefficient.
  static_bodies_.push_back(make_static(shapes_.back().get(), at, spec_.ground_friction, BodyKind::Obstacle, index));
  world_->addRigidBody(static_bodies_.back().get());
}

namespace {

// Bullet keeps the moving bodies in a protected array, reached through a member pointer formed
// in a derived class.
struct WorldAccess : btDiscreteDynamicsWorld {
  static constexpr auto moving = &WorldAccess::m_nonStaticRigidBodies;
};

// Every pair, for processAllOverlappingPairs to remove (each releasing its contact algorithm
// and manifold).
struct EveryPair final : btOverlapCallback {
  bool processOverlap(btBroadphasePair& /*pair*/) override { return true; }
};

}  // namespace

void BulletWorld::remove_all_bodies() {
  btDiscreteDynamicsWorld& w = *world_;
  EveryPair every;
  w.getBroadphase()->getOverlappingPairCache()->processAllOverlappingPairs(&every, w.getDispatcher());
  // Bullet finds what it removes by a linear search from the front: take the front each time.
  while (w.getNumConstraints() > 0) w.removeConstraint(w.getConstraint(0));
  btAlignedObjectArray<btRigidBody*>& moving = w.*WorldAccess::moving;
  while (moving.size() > 0) w.removeRigidBody(moving[0]);
}

void BulletWorld::time_phases(bool on) {
  if (island_world_ != nullptr) island_world_->time_phases(on);
}

const IslandWorld::Phases* BulletWorld::phases() const {
  return island_world_ != nullptr ? &island_world_->phases() : nullptr;
}

void BulletWorld::step() {
  world_->stepSimulation(time_step_, 0, time_step_);
  ++steps_;
}

void BulletWorld::for_each_chunk(int count, const std::function<void(int, int)>& body) {
  if (pool_ == nullptr || pool_->threads() == 1 || count < kMinParallel) {
    if (count > 0) body(0, count);
    return;
  }
  pool_->for_chunks(count, kRobotChunk, [&body](int begin, int end, int) { body(begin, end); });
}

}  // namespace polyform
