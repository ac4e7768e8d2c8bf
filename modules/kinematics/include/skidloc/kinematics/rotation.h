#pragma once
// Body-to-inertial rotation of paper §III-A, eq. (1), and its use on vectors with Jacobians.

#include <Eigen/Core>

namespace skidloc::kinematics
{
/** Attitude Θ = [φ θ ψ] (roll, pitch, yaw) [rad], Z-Y-X Euler angles. */
using Euler = Eigen::Vector3d;

/** Partial derivatives of C_B^I with respect to φ, θ and ψ. */
struct RotationDerivatives
{
	Eigen::Matrix3d d_roll, d_pitch, d_yaw;
};

/** The sines and cosines of Θ, computed once for the functions below (one sincos per angle;
 *  an EKF step would otherwise evaluate them several times per attitude). */
struct EulerTrig
{
	explicit EulerTrig(const Euler& e);
	double sf, cf;  ///< roll φ
	double st, ct;  ///< pitch θ
	double sp, cp;  ///< yaw ψ
};

/** C_B^I(Θ) of eq. (1): maps body-frame vectors to the inertial frame.
 *  If `d` is given, it receives ∂C/∂φ, ∂C/∂θ, ∂C/∂ψ (used by (15), (16), (18)). */
Eigen::Matrix3d rotationBodyToInertial(const Euler& euler, RotationDerivatives* d = nullptr);
Eigen::Matrix3d rotationBodyToInertial(const EulerTrig& t, RotationDerivatives* d = nullptr);

/** v_I = C_B^I(Θ) v_B, eq. (4b) term. J_euler = ∂v_I/∂Θ (the F_V block of (15)). */
Eigen::Vector3d bodyToInertial(const Euler& euler, const Eigen::Vector3d& v_body,
                               Eigen::Matrix3d* J_euler = nullptr);
Eigen::Vector3d bodyToInertial(const EulerTrig& t, const Eigen::Vector3d& v_body,
                               Eigen::Matrix3d* J_euler = nullptr);

/** v_B = (C_B^I)^T v_I, eq. (11). J_euler = ∂v_B/∂Θ (H_Θ of (16)); J_v = ∂v_B/∂v_I (H_V). */
Eigen::Vector3d inertialToBody(const Euler& euler, const Eigen::Vector3d& v_world,
                               Eigen::Matrix3d* J_euler = nullptr, Eigen::Matrix3d* J_v = nullptr);
Eigen::Vector3d inertialToBody(const EulerTrig& t, const Eigen::Vector3d& v_world,
                               Eigen::Matrix3d* J_euler = nullptr, Eigen::Matrix3d* J_v = nullptr);

}  // namespace skidloc::kinematics
