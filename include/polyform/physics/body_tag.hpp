#pragma once
// What a Bullet collision object stands for, stored in its user indices
// (user index = kind, user index 2 = robot id or obstacle index).

namespace polyform {

enum class BodyKind : int { Ground = 0, Robot = 1, Obstacle = 2 };

}  // namespace polyform
