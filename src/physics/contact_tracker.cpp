#include "polyform/physics/contact_tracker.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>

#include "polyform/physics/body_tag.hpp"

namespace polyform {

void ContactTracker::update(const btCollisionDispatcher& dispatcher, double time) {
  touching_.clear();
  const int n = dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const int points = m->getNumContacts();
    if (points == 0) continue;
    const auto kind0 = static_cast<BodyKind>(m->getBody0()->getUserIndex());
    const auto kind1 = static_cast<BodyKind>(m->getBody1()->getUserIndex());
    if (kind0 == BodyKind::Ground || kind1 == BodyKind::Ground) continue;
    if (kind0 != BodyKind::Robot && kind1 != BodyKind::Robot) continue;
    bool touching = false;
    for (int k = 0; k < points && !touching; ++k) touching = m->getContactPoint(k).getDistance() <= 0.0;
    if (!touching) continue;
    const int id0 = m->getBody0()->getUserIndex2();
    const int id1 = m->getBody1()->getUserIndex2();
    if (kind0 == BodyKind::Robot && kind1 == BodyKind::Robot) {
      if (id0 == id1) continue;  // a robot's own parts (filtered by Bullet already)
      touching_.emplace_back(std::min(id0, id1), true, std::max(id0, id1));
    } else if (kind0 == BodyKind::Robot) {
      touching_.emplace_back(id0, false, id1);
    } else {
      touching_.emplace_back(id1, false, id0);
    }
  }
  // Several manifolds (chassis, wheels) can stand for one pair: sorted, unique, so onsets come
  // out in a fixed order.
  std::sort(touching_.begin(), touching_.end());
  touching_.erase(std::unique(touching_.begin(), touching_.end()), touching_.end());
  for (const auto& key : touching_) {
    auto [it, fresh] = last_seen_.try_emplace(key, time);
    if (fresh) {
      onsets_.push_back({time, std::get<0>(key), std::get<1>(key), std::get<2>(key)});
    } else {
      it->second = time;
    }
  }
  for (auto it = last_seen_.begin(); it != last_seen_.end();) {
    it = (time - it->second > release_) ? last_seen_.erase(it) : std::next(it);
  }
}

void ContactTracker::drain(std::vector<ContactOnset>& out) {
  out.insert(out.end(), onsets_.begin(), onsets_.end());
  onsets_.clear();
}

}  // namespace polyform
