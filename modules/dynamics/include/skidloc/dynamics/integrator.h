#pragma once
// Fixed-step integration of robot_dynamics.h.

#include <skidloc/dynamics/robot_dynamics.h>

namespace skidloc::dynamics
{
/** One classical Runge–Kutta (RK4) step of dt [s] with wheel speeds and ground materials held
 *  over the step. Returns the new state; `out` (optional) gets the dynamics at the start. */
PlanarState rk4Step(const RobotDynamicsParams& p, const PlanarState& s, double omega_l,
                    double omega_r, const std::array<const TerrainMaterial*, kWheels>& ground,
                    double dt, DynamicsOutput* out = nullptr);
}  // namespace skidloc::dynamics
