#include "polyform/physics/island_dispatcher.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include "polyform/physics/body_tag.hpp"
#include "polyform/physics/prefetch.hpp"

namespace polyform {
namespace {

bool is_ground(const btBroadphaseProxy* proxy) {
  const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
  return object->getUserIndex() == static_cast<int>(BodyKind::Ground);
}

// A wheel and the chassis it is hinged to: DiffDriveBody adds the hinge with collisions
// between the two disabled, so Bullet's near callback would find needsCollision false and do
// nothing.
bool own_wheel(const btBroadphasePair& pair) {
  const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  constexpr int kRobot = static_cast<int>(BodyKind::Robot);
  return pair.m_algorithm == nullptr && a->getUserIndex() == kRobot && b->getUserIndex() == kRobot &&
         a->getUserIndex2() == b->getUserIndex2() && a->getUserIndex3() != b->getUserIndex3();
}

constexpr int kPairChunk = 128;  // pairs per hand-out
constexpr int kGroundAhead = 6;  // ground pairs whose bodies are fetched ahead of the one in hand

}  // namespace

IslandDispatcher::Kind IslandDispatcher::kind_of(const btBroadphasePair& pair) {
  if (own_wheel(pair)) return Kind::Own;
  if (pair.m_algorithm != nullptr && (is_ground(pair.m_pProxy0) || is_ground(pair.m_pProxy1))) return Kind::Ground;
  return Kind::Other;
}

void IslandDispatcher::classify(const btBroadphasePair* array, int n) {
  // Each pair's kind depends only on the pair itself, which processing others does not change.
  kinds_.resize(static_cast<std::size_t>(n));
  bodies_.resize(2 * static_cast<std::size_t>(n));
  pool_.for_chunks(n, kPairChunk, [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(i);
      kinds_[k] = kind_of(array[i]);
      bodies_[2 * k] = static_cast<const btCollisionObject*>(array[i].m_pProxy0->m_clientObject);
      bodies_[2 * k + 1] = static_cast<const btCollisionObject*>(array[i].m_pProxy1->m_clientObject);
    }
  });
}

int IslandDispatcher::take_ground_ahead(btOverlappingPairCache* pairs) {
  const int n = pairs->getNumOverlappingPairs();
  const btBroadphasePair* array = pairs->getOverlappingPairArrayPtr();
  classify(array, n);
  ahead_.clear();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (kinds_[k] == Kind::Ground) ahead_.push_back({array[i], bodies_[2 * k], bodies_[2 * k + 1]});
  }
  return static_cast<int>(ahead_.size());
}

bool IslandDispatcher::needs_ground_collision(const btCollisionObject* first, const btCollisionObject* second) {
  const bool ground_first = first->getUserIndex() == static_cast<int>(BodyKind::Ground);
  const btCollisionObject* ground = ground_first ? first : second;
  const btCollisionObject* body = ground_first ? second : first;
  // Bullet's needsCollision, without searching the body's list of bodies it does not collide
  // with for the ground (a cache miss per pair): a constraint that disables collisions between
  // its bodies puts each in the other's list, so if the ground's list is empty no body's list
  // holds the ground. polyform calls setIgnoreCollisionCheck nowhere, and its bodies keep
  // Bullet's checkCollideWithOverride.
  if (ground->getNumObjectsWithoutCollision() != 0) return needsCollision(first, second);
  return ground->isActive() || body->isActive();
}

void IslandDispatcher::near_ground(const Ahead& ahead, const btDispatcherInfo& info) {
  // btCollisionDispatcher::defaultNearCallback for a pair whose algorithm exists, discrete, with
  // the bodies it would read through the pair's proxies.
  if (!needs_ground_collision(ahead.first, ahead.second)) return;
  const btCollisionObjectWrapper first(nullptr, ahead.first->getCollisionShape(), ahead.first,
                                       ahead.first->getWorldTransform(), -1, -1);
  const btCollisionObjectWrapper second(nullptr, ahead.second->getCollisionShape(), ahead.second,
                                        ahead.second->getWorldTransform(), -1, -1);
  btManifoldResult result(&first, &second);
  ahead.pair.m_algorithm->processCollision(&first, &second, info, &result);
}

void IslandDispatcher::dispatch_ground_ahead(int begin, int end, const btDispatcherInfo& info) {
  const btNearCallback near = getNearCallback();
  if (near != &btCollisionDispatcher::defaultNearCallback ||
      info.m_dispatchFunc != btDispatcherInfo::DISPATCH_DISCRETE) {
    const auto at = [this](int k) -> const btBroadphasePair& { return ahead_[static_cast<std::size_t>(k)].pair; };
    for (int i = begin; i < end; ++i) {
      prefetch_pairs_ahead<true>(i, end, at);
      near(ahead_[static_cast<std::size_t>(i)].pair, *this, info);
    }
    return;
  }
  for (int i = begin; i < end; ++i) {
    if (const int k = i + kGroundAhead; k < end) {
      const Ahead& later = ahead_[static_cast<std::size_t>(k)];
      prefetch_whole<btCollisionObject>(later.first);
      prefetch_whole<btCollisionObject>(later.second);
      __builtin_prefetch(later.pair.m_algorithm);
    }
    near_ground(ahead_[static_cast<std::size_t>(i)], info);
  }
}

void IslandDispatcher::dispatch_other_pairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info) {
  const int n = pairs->getNumOverlappingPairs();
  btBroadphasePair* array = pairs->getOverlappingPairArrayPtr();
  const btNearCallback near = getNearCallback();
  for (int i = 0; i < n; ++i) {
    if (kind_of(array[i]) == Kind::Other) near(array[i], *this, info);
  }
}

void IslandDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                                 btDispatcher* dispatcher) {
  const int n = pairs->getNumOverlappingPairs();
  if (n < min_parallel_ || pool_.threads() == 1) {
    btCollisionDispatcher::dispatchAllCollisionPairs(pairs, info, dispatcher);
    return;
  }
  // Bullet sorts the pairs first when asked for deterministic pairs; the pool is not used then.
  if (info.m_deterministicOverlappingPairs) {
    btCollisionDispatcher::dispatchAllCollisionPairs(pairs, info, dispatcher);
    return;
  }
  btBroadphasePair* array = pairs->getOverlappingPairArrayPtr();
  const btNearCallback near = getNearCallback();
  classify(array, n);  // on all threads: reading the pairs' bodies is most of the cost
  ground_.clear();
  for (int i = 0; i < n; ++i) {
    const Kind kind = kinds_[static_cast<std::size_t>(i)];
    if (kind == Kind::Ground) {
      ground_.push_back(&array[i]);
    } else if (kind == Kind::Other) {
      near(array[i], *this, info);
    }
  }
  pool_.for_chunks(static_cast<int>(ground_.size()), kPairChunk, [&](int begin, int end, int) {
    const auto at = [this](int k) -> const btBroadphasePair& { return *ground_[static_cast<std::size_t>(k)]; };
    for (int i = begin; i < end; ++i) {
      prefetch_pairs_ahead<true>(i, end, at);
      near(*ground_[static_cast<std::size_t>(i)], *this, info);
    }
  });
}

}  // namespace polyform
