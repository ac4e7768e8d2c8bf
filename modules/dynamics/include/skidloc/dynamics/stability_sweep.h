#pragma once
// The empirical test of skid motion stability (paper §IV-B) with the simulator's dynamics:
// steady wheel-speed pairs driven from rest until the motion settles, each run judged stable
// or not from what the dynamics do (docs/results.md, "Stability condition against the
// dynamics").

#include <skidloc/dynamics/robot_dynamics.h>

#include <string>
#include <vector>

namespace skidloc::dynamics
{
struct SweepOptions
{
	/** Rim speeds of the outer wheels [m/s]. */
	std::vector<double> outer_speeds{0.3, 0.6, 0.9, 1.2, 1.5};
	/** No-slip turning radii (W/2)(ω_L + ω_R)/|ω_R − ω_L| [m]; 0: a pivot turn. */
	std::vector<double> radii{0,   0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7,
	                          0.8, 0.9, 1.0, 1.25, 1.5, 2.0,  2.5, 3.0,  4.0, 5.0,  7.0, 10.0};
	double ramp = 0.5;           ///< the wheel speeds rise linearly from rest over this [s]
	double duration = 8.0;       ///< of a run [s]
	double window = 1.0;         ///< the run is judged on its last two windows of this length [s]
	double dt = 1e-3;            ///< RK4 step [s] (the simulator's 1 kHz)
	double max_sliding = 0.5;    ///< past the peak: some wheel slides in more of the last window
	double max_s_drift = 0.01;   ///< diverging: mean S moves more than this between windows [m]
	double max_vy_drift = 0.01;  ///< ... or mean v_Gy more than this [m/s]
	double min_yaw_ratio = 0.5;  ///< turn lost: ψ̇ below this share of r(ω_R − ω_L)/W
};

/** One run: a steady wheel-speed pair from rest, judged on the last window. */
struct SweepRun
{
	double outer_speed = 0, radius = 0;     ///< as commanded [m/s, m]
	double omega_l = 0, omega_r = 0;        ///< [rad/s]
	double v_x = 0, v_y = 0, yaw_rate = 0;  ///< means over the last window, of G in B
	double S = 0;                           ///< −v_Gy/ψ̇ of those means [m]
	double sliding_share = 0;  ///< share of the last window in which some wheel slid [–]
	double s_drift = 0;        ///< |mean S (last window) − mean S (the one before)| [m]
	double vy_drift = 0;       ///< the same for v_Gy [m/s]
	double yaw_ratio = 0;      ///< ψ̇ / (r(ω_R − ω_L)/W); 1 for a straight run [–]
	bool past_peak = false;    ///< sliding_share > max_sliding
	bool diverging = false;    ///< drifts above their limits, or a non-finite state
	bool turn_lost = false;    ///< yaw_ratio < min_yaw_ratio
	bool stable() const { return !past_peak && !diverging && !turn_lost; }
};

/** Drives the left turn of no-slip `radius` [m] at outer rim speed `outer_speed` [m/s] from
 *  rest with rk4Step() on `ground` under every wheel, and judges it. */
SweepRun runSteadyTurn(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                       double outer_speed, double radius, const SweepOptions& o = {});

/** Every (outer speed, radius) pair of `o`, speeds outermost. */
std::vector<SweepRun> sweepStability(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                     const SweepOptions& o = {});

/** The empirical boundary: the smallest no-slip radius [m] whose run at `outer_speed` is
 *  stable, by bisection to `tolerance` on [0, max_radius] (the sweeps find stability growing
 *  with the radius); 0 if a pivot turn is stable, +inf if no radius up to max_radius is. */
double empiricalMinStableRadius(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                double outer_speed, const SweepOptions& o = {},
                                double tolerance = 0.005, double max_radius = 20.0);

/** The sweep of one material beside what the stability conditions predict for it. */
struct StabilityComparison
{
	std::string terrain;
	std::vector<double> outer_speeds;  ///< [m/s]
	/** Smallest stable no-slip radius per outer speed [m] (+inf: none up to the search's
	 *  limit): from the simulated runs (bisection), and from the derived condition. */
	std::vector<double> empirical, derived;
	double paper = 0;            ///< R_min of (31) [m], the same for every speed
	std::vector<SweepRun> runs;  ///< the grid of the options
	/** Per run: stable by the derived condition (steady-turn friction_reserve ≥ 0). */
	std::vector<bool> derived_stable;
	/** Share of the grid runs that each condition classifies as the dynamics do [–]: (31)
	 *  with the commanded no-slip radius (as the slide monitor uses it), the derived
	 *  friction-peak condition, and the derived S dynamics alone (which call every turn
	 *  stable when 1 − m L²/(4 I_G) > 0). */
	double agreement_paper = 0, agreement_derived = 0, agreement_s_dynamics = 0;
	/** The same for the derived condition evaluated with another material's friction (what a
	 *  monitor that assumes one terrain predicts on this one) [–]. */
	double agreement_derived_assumed = 0;
	std::string assumed_terrain;
	/** Unstable runs by the criterion that flagged them (a run may have several). */
	std::size_t past_peak = 0, diverging = 0, turn_lost = 0, unstable = 0;
};

/** Runs the grid and the boundary searches of `o` for `ground`, with `paper_min_radius` the
 *  R_min of (31) [m] and `assumed` the material of agreement_derived_assumed (default:
 *  `ground` itself). */
StabilityComparison compareStability(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                     double paper_min_radius, const SweepOptions& o = {},
                                     const TerrainMaterial* assumed = nullptr);

}  // namespace skidloc::dynamics
