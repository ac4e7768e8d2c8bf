#pragma once
// The robot dynamics exactly as printed in eq. (26a)–(26c), for comparison with the
// rigid-body model of robot_dynamics.h (docs/equations.md, "(26) against rigid-body").

#include <skidloc/dynamics/friction.h>

#include <Eigen/Core>

namespace skidloc::dynamics
{
struct PaperDynamicsInput
{
	double v_x = 0, v_y = 0, yaw_rate = 0;  ///< of G in B
	double omega_l = 0, omega_r = 0;        ///< [rad/s]
	double slip_l = 0, slip_r = 0;          ///< λ_1 (left) and λ_3 (right)
};

/** (v̇_Gx, v̇_Gy, ψ̈) of (26a)–(26c) for a robot with mass centre at G and equal loads. */
Eigen::Vector3d paperDynamics(const FrictionCurve& f, double r, double W, double L, double m,
                              double I_G, double g, const PaperDynamicsInput& in);

}  // namespace skidloc::dynamics
