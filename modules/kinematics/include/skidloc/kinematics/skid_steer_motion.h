#pragma once
// The skid-steer motion model: wheel speeds over an interval → pose increment of G and its
// covariance, from the ICR/slip kinematics (6)–(10). Shared by CActionSkidSteerMovement and
// the WheelOdometry estimator.

#include <skidloc/kinematics/body_velocity.h>
#include <skidloc/kinematics/s_model.h>

#include <Eigen/Core>

namespace skidloc::kinematics
{
struct SkidSteerGeometry
{
	double wheel_radius = 0.11;  ///< r [m]
	double track_width = 0.40;   ///< W [m]
	SModel s_model;              ///< eq. (10)
};

/** Input noise: wheel speeds σ_ω = omega_rel·|ω| + omega_abs, and the Ŝ error σ_S. */
struct MotionNoise
{
	double omega_rel = 0.02;  ///< fraction of |ω|
	double omega_abs = 0.01;  ///< [rad/s]
	double s_std = 0.05;      ///< [m], spread of S around Ŝ(γ) (e_S in (30))
};

/** Pose increment (dx, dy, dyaw) of G in the body frame at the interval start, and its
 *  covariance. */
struct PoseIncrement
{
	Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< [m, m, rad]
	Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
	PlanarTwist twist;  ///< the constant twist of G that was integrated
	double gamma = 0;   ///< eq. (9) of the wheel state
	double S = 0;       ///< Ŝ(γ) of eq. (10) used for the lateral velocity [m]
};

/** Exponential map of SE(2): the increment of a constant body twist τ = (v_x, v_y, ψ̇)·dt.
 *  J receives ∂increment/∂τ. */
Eigen::Vector3d se2Exp(const Eigen::Vector3d& tau, Eigen::Matrix3d* J = nullptr);

/** Twist of G for wheel speeds and slips with S = Ŝ(γ) + e_S (eq. (9), (10), (6), (3)).
 *  J_u receives ∂(v_x, v_y, ψ̇)/∂(ω_L, ω_R, e_S) with slips held fixed. */
PlanarTwist skidSteerTwist(const SkidSteerGeometry& g, const WheelState& w, double e_S = 0.0,
                           Eigen::Matrix3d* J_u = nullptr, double* gamma_out = nullptr,
                           double* S_out = nullptr);

/** Integrates a constant wheel state over dt [s] (> 0). */
PoseIncrement skidSteerIncrement(const SkidSteerGeometry& g, const WheelState& w, double dt,
                                 const MotionNoise& noise);

}  // namespace skidloc::kinematics
