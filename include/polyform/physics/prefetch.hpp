#pragma once
// Asking for memory before a loop reaches it, for the physics step's passes over Bullet's
// objects: each is reached through a pointer (a body is some 20 cache lines, a pair's bodies are
// three pointers deep), which the processor does not fetch ahead by itself.
#include <btBulletDynamicsCommon.h>

#include <cstddef>

namespace polyform {

/// Asks for every cache line of a T at `object`.
template <typename T>
inline void prefetch_whole(const void* object) {
  const char* at = static_cast<const char*>(object);
  for (std::size_t k = 0; k < sizeof(T); k += 64) __builtin_prefetch(at + k);
}

/// Asks for the part of a contact manifold a solve reads when it holds one point (a wheel on the
/// ground): Bullet's layout puts the four points first and the bodies and point count after
/// them. A hint only: a manifold laid out otherwise is read as before, a little slower.
inline void prefetch_manifold(const btPersistentManifold* manifold) {
  constexpr std::size_t kPoints = 16;  // the points' offset, after the 16-byte aligned type tag
  constexpr std::size_t kTail = kPoints + MANIFOLD_CACHE_SIZE * sizeof(btManifoldPoint);
  const char* at = reinterpret_cast<const char*>(manifold);
  for (std::size_t k = 0; k < kPoints + sizeof(btManifoldPoint); k += 64) __builtin_prefetch(at + k);
  for (std::size_t k = kTail; k < sizeof(btPersistentManifold); k += 64) __builtin_prefetch(at + k);
  __builtin_prefetch(at + sizeof(btPersistentManifold) - 1);
}

/// For a loop at pair `i` of [.., end) (`pair_at(k)` the k-th pair): the proxies (and, with
/// kAlgorithm, the collision algorithm) of the pair four ahead, and the two bodies of the pair two
/// ahead, whose proxies have arrived by then.
template <bool kAlgorithm, typename PairAt>
inline void prefetch_pairs_ahead(int i, int end, const PairAt& pair_at) {
  if (i + 4 < end) {
    const btBroadphasePair& p = pair_at(i + 4);
    __builtin_prefetch(p.m_pProxy0);
    __builtin_prefetch(p.m_pProxy1);
    if (kAlgorithm) __builtin_prefetch(p.m_algorithm);
  }
  if (i + 2 < end) {
    const btBroadphasePair& p = pair_at(i + 2);
    prefetch_whole<btCollisionObject>(p.m_pProxy0->m_clientObject);
    prefetch_whole<btCollisionObject>(p.m_pProxy1->m_clientObject);
  }
}

}  // namespace polyform
