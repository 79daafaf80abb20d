#pragma once
// What a Bullet collision object stands for, stored in its user indices
// (user index = kind, user index 2 = robot id or obstacle index, user index 3 = which part of a
// robot).

namespace polyform {

enum class BodyKind : int { Ground = 0, Robot = 1, Obstacle = 2 };
/// A robot's chassis or one of its wheels (a wheel and its own chassis are hinged together and
/// never collide).
enum class RobotPart : int { Chassis = 0, Wheel = 1 };

}  // namespace polyform
