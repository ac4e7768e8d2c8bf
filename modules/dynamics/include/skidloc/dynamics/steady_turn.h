#pragma once
// The stability condition re-derived from the corrected (26) (docs/equations.md, "(28)–(31)
// Stability: derived"): the S dynamics of the stable region, and the steady turn of a pair of
// wheel speeds with the friction reserve its wheels keep.

#include <skidloc/dynamics/robot_dynamics.h>
#include <skidloc/dynamics/stability.h>

#include <array>
#include <functional>
#include <limits>
#include <vector>

namespace skidloc::dynamics
{
/** The geometry of stability.h for a robot of the planar dynamics. */
StabilityGeometry stabilityGeometry(const RobotDynamicsParams& p);

/** Ṡ = −rate·S + forcing: the S dynamics derived from (3) and the corrected (26b), (26c). */
struct SDynamics
{
	double rate = 0;     ///< [1/s]; > 0: S decays towards forcing/rate
	double forcing = 0;  ///< [m/s]
};

/** The S dynamics of the stable region (μ = Kλ, μ_y = K_y β; mass centre at G, equal loads,
 *  wheel speeds > 0), for the turn (v_Gx, ψ̇) the robot is in:
 *  rate = (g/2)[v2 (K_y − m(K W² + K_y L²)/(4 I_G)) + (m K W/(2 I_G)) (v_Gx/ψ̇) v1],
 *  forcing = v_Gx, with v1 = u1 − u2, v2 = u1 + u2, u = 1/(rω) as in (26). With K_y = K this is
 *  the paper's (28) with both m/I_G terms of the opposite sign plus (26b)'s centripetal
 *  forcing; without slip, (v_Gx/ψ̇) v1/v2 = W/2 and the rate is (g K_y v2/2)(1 − m L²/(4 I_G)),
 *  whatever the radius. */
SDynamics derivedSDynamics(const StabilityGeometry& g, double K, double K_y, double omega_l,
                           double omega_r, double v_x, double yaw_rate, double gravity = 9.81);

/** A steady turn of the planar dynamics in the stable region. */
struct SteadyTurn
{
	double v_x = 0, v_y = 0, yaw_rate = 0;  ///< of G in B [m/s, m/s, rad/s]
	/** −v_Gy/ψ̇, eq. (3) [m]; NaN when |ψ̇| < 1e-9 rad/s. */
	double S = std::numeric_limits<double>::quiet_NaN();
	std::array<double, kWheels> slip{};          ///< λ_i, eq. (2) (regularised as the dynamics)
	std::array<double, kWheels> lateral_slip{};  ///< β_i = v_iy/(r|ω_i|)
	/** 1 − max_i max(|λ_i|/λ_m, |β_i|/β_m): the share of the friction peak that the wheel
	 *  nearest to its peak still has. < 0: a wheel is past its peak, so the motion is unstable
	 *  by the paper's definition (|λ_i| ≤ λ_m, §IV-B) extended to the lateral slip. */
	double friction_reserve = 1;
	bool converged = false;  ///< the Newton iteration met its tolerance
};

/** Solves v̇_x = v̇_y = ψ̈ = 0 of the equations of robotDynamics() for the wheel speeds ω_L,
 *  ω_R [rad/s] on `ground`, with the friction laws of the stable region continued linearly
 *  (μ = Kλ, μ_y = K_y β: the first branch of (25)), the rotating-frame terms, the mass-centre
 *  offset and rolling resistance. Where friction_reserve ≥ 0 this is exactly the steady state
 *  of robotDynamics(); where it is < 0 it is the turn the stable-region analysis predicts. */
SteadyTurn steadyTurn(const RobotDynamicsParams& p, const TerrainMaterial& ground, double omega_l,
                      double omega_r);

/** Wheel speeds (ω_L, ω_R) [rad/s] of a left turn of no-slip radius `radius` ≥ 0 [m] (0: a
 *  pivot turn) with the outer (right) wheels' rim speed `outer_speed` [m/s]. */
std::array<double, 2> wheelSpeedsForTurn(const RobotDynamicsParams& p, double outer_speed,
                                         double radius);

/** The smallest radius in [0, max_radius] for which `stable` holds, by bisection to
 *  `tolerance` [m], for a `stable` that holds from some radius up: 0 if it holds at 0, +inf if
 *  not at max_radius. */
double smallestStableRadius(const std::function<bool(double radius)>& stable, double max_radius,
                            double tolerance);

/** The derived stability condition as a radius: the smallest no-slip turning radius [m]
 *  whose steady turn at rim speed `outer_speed` [m/s] of the outer wheels keeps
 *  friction_reserve ≥ 0 (bisection to 1 mm on [0, max_radius], assuming the reserve grows
 *  with the radius, as the sweeps of docs/results.md find); 0 if a pivot turn keeps it, +inf
 *  if no radius up to max_radius does. */
double derivedMinStableRadius(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                              double outer_speed, double max_radius = 100.0);

/** derivedMinStableRadius() as a function of the wheel speeds, for the slide monitor:
 *  computed at rim speeds of the outer wheels on a grid of `step` [m/s] on first use, and
 *  interpolated linearly between them. */
class DerivedStabilityBoundary
{
public:
	DerivedStabilityBoundary(const RobotDynamicsParams& p, const TerrainMaterial& ground,
	                         double step = 0.02);
	/** The smallest stable no-slip turning radius [m] at the outer rim speed of ω_L, ω_R
	 *  [rad/s] (+inf: none). */
	double operator()(double omega_l, double omega_r);

private:
	RobotDynamicsParams p_;
	TerrainMaterial ground_;
	double step_;
	std::vector<double> radius_;  ///< per grid speed; NaN: not computed yet
	double at(std::size_t i);
};

}  // namespace skidloc::dynamics
