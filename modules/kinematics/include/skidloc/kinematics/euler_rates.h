#pragma once
// Euler-angle rates from body angular rates, eq. (4c)–(4e) (f_Θ of (14)).

#include <skidloc/kinematics/rotation.h>

namespace skidloc::kinematics
{
/** Θ̇ = f_Θ(Θ, ω_B), eq. (4c)–(4e). ω_B [rad/s] in the body frame.
 *  J_euler = ∂f_Θ/∂Θ (the F_Θ of (15)); J_omega = ∂f_Θ/∂ω_B.
 *  Singular at θ = ±π/2 (gimbal lock); callers keep |θ| well below that. */
Eigen::Vector3d eulerRates(const Euler& euler, const Eigen::Vector3d& omega_body,
                           Eigen::Matrix3d* J_euler = nullptr, Eigen::Matrix3d* J_omega = nullptr);
Eigen::Vector3d eulerRates(const EulerTrig& t, const Eigen::Vector3d& omega_body,
                           Eigen::Matrix3d* J_euler = nullptr, Eigen::Matrix3d* J_omega = nullptr);

}  // namespace skidloc::kinematics
