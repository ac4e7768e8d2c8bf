#pragma once
// Longitudinal wheel slip, eq. (2), and the sign-clipping rule of eq. (7).

namespace skidloc::kinematics
{
/** λ = (rω − v_x)/(rω), eq. (2). r [m], ω [rad/s], v_x wheel-centre speed [m/s].
 *  Returns 0 when |rω| is below `min_rim_speed` [m/s] (slip is undefined at standstill). */
double wheelSlip(double r, double omega, double v_x, double min_rim_speed = 1e-3);

/** Slips after the clipping of eq. (7): the faster (outer) side keeps only driving slip
 *  (λ' ≥ 0) and the slower (inner) side only braking slip (λ' ≤ 0). */
struct ClippedSlips
{
	double left, right;
};
ClippedSlips clipSlips(double omega_l, double omega_r, double lambda_l, double lambda_r);

/** Speed of a side's wheel centres from its wheel speed and slip, inverse of (2) [m/s]. */
inline double wheelCentreSpeed(double r, double omega, double lambda)
{
	return r * omega * (1.0 - lambda);
}

}  // namespace skidloc::kinematics
