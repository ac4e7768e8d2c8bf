#pragma once
// Body-frame velocity constraints of the IMU point M: v_Bx (6)–(7), v_By (8), v_Bz (5).
// The IMU-offset and S sign terms are the rigid-body forms derived in docs/equations.md
// ("Body velocities at the IMU"); the printed (6) and (8) differ from them as noted there.

#include <skidloc/kinematics/icr.h>

namespace skidloc::kinematics
{
/** Wheel speeds of both sides and their slips. */
struct WheelState
{
	double omega_l = 0, omega_r = 0;    ///< [rad/s]
	double lambda_l = 0, lambda_r = 0;  ///< eq. (2), dimensionless
};

/** Forward speed of G from the wheels, the bracket of eq. (6):
 *  v_Gx = r/2 [(ω_L + ω_R) − (λ'_L ω_L + λ'_R ω_R)], with λ' from (7) when `clip`
 *  is true, else the raw slips (eq. (6) without slip feedback: pass zero slips). */
double forwardSpeedFromWheels(double r, const WheelState& w, bool clip = true);

/** Yaw rate implied by the two sides' wheel-centre speeds (rigid body):
 *  ψ̇ = [rω_R(1−λ_R) − rω_L(1−λ_L)]/W [rad/s]. */
double yawRateFromWheels(double r, double W, const WheelState& w);

/** v_Bx at the IMU mounted at (x_M, y_M), eq. (6) derived: v_Gx − y_M ψ̇ [m/s]. */
double imuForwardVelocity(double v_Gx, double yaw_rate, double imu_y);

/** v_By at the IMU, eq. (8) derived with (3): (x_M − S) ψ̇ [m/s]. */
double imuLateralVelocity(double S, double yaw_rate, double imu_x);

/** v_Bz = 0 on firm ground, eq. (5). */
constexpr double imuVerticalVelocity()
{
	return 0.0;
}

/** Full planar twist of G from wheels and S: (v_Gx of (6), −Sψ̇ by (3), ψ̇). */
PlanarTwist twistFromWheels(double r, double W, const WheelState& w, double S, bool clip = true);

}  // namespace skidloc::kinematics
