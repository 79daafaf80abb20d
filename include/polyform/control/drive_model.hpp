#pragma once
// The unicycle's rigid-body model as the low-level layer and the acceleration cap see it:
// plain numbers, no physics engine. models/robot_model.hpp derives one from a robot model file.

namespace polyform {

/// Coupled longitudinal/yaw dynamics of a differential-drive robot about its axle midpoint
/// (v forward speed, omega yaw rate, d the chassis centre of mass ahead of the axle):
///   M_e v' - m_d omega^2 = (tau_R + tau_L) / r
///   J_e omega' + m_d v omega = b (tau_R - tau_L) / r
struct DriveModel {
  double r = 0.35;         ///< m, wheel radius
  double b = 0.65;         ///< m, half the track width (wheel centre to axle midpoint)
  double M_e = 360.0;      ///< kg, total mass plus 2 I_w / r^2 (wheel spin inertia)
  double J_e = 178.0;      ///< kg m^2, yaw inertia about the axle midpoint plus 2 I_w b^2 / r^2
  double m_d = 90.0;       ///< kg m, chassis mass times its centre-of-mass offset d ahead of the axle
  double tau_max = 350.0;  ///< N m, motor torque limit per wheel
};

/// What limits the acceleration besides the motors: friction at the driven wheels (the caster
/// carries no tangential force) and tipping about the support triangle.
struct TractionModel {
  double mu = 0.9;  ///< Coulomb coefficient wheel/ground (as the physics engine combines them)
  double g = 9.81;  ///< m/s^2
  double h = 0.35;  ///< m, height of the whole robot's centre of mass
  double d = 0.26;  ///< m, whole robot's centre of mass ahead of the axle midpoint
  double c = 1.1;   ///< m, caster contact ahead of the axle midpoint
  double b = 0.65;  ///< m, half the track width
};

}  // namespace polyform
