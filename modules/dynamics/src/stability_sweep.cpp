#include <skidloc/dynamics/integrator.h>
#include <skidloc/dynamics/stability_sweep.h>
#include <skidloc/dynamics/steady_turn.h>

#include <algorithm>
#include <cmath>

namespace skidloc::dynamics
{
namespace
{
/** Sums over one judging window. */
struct Window
{
	double v_x = 0, v_y = 0, yaw_rate = 0;
	int n = 0, sliding = 0;
	double mean(double sum) const { return n ? sum / n : 0.0; }
	double S() const { return std::abs(mean(yaw_rate)) > 1e-6 ? -mean(v_y) / mean(yaw_rate) : 0.0; }
};

void judge(const SweepOptions& o, const Window& before, const Window& last, double yaw_cmd,
           SweepRun& run)
{
	run.v_x = last.mean(last.v_x);
	run.v_y = last.mean(last.v_y);
	run.yaw_rate = last.mean(last.yaw_rate);
	run.S = last.S();
	run.sliding_share = last.n ? double(last.sliding) / last.n : 0.0;
	run.s_drift = std::abs(last.S() - before.S());
	run.vy_drift = std::abs(run.v_y - before.mean(before.v_y));
	run.yaw_ratio = std::abs(yaw_cmd) > 1e-9 ? run.yaw_rate / yaw_cmd : 1.0;
	run.past_peak = run.sliding_share > o.max_sliding;
	run.diverging =
	    run.diverging || !(run.s_drift <= o.max_s_drift) || !(run.vy_drift <= o.max_vy_drift);
	run.turn_lost = !(run.yaw_ratio >= o.min_yaw_ratio);
}
}  // namespace

SweepRun runSteadyTurn(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                       double outer_speed, double radius, const SweepOptions& o)
{
	SweepRun run;
	run.outer_speed = outer_speed;
	run.radius = radius;
	const auto w = wheelSpeedsForTurn(p, outer_speed, radius);
	run.omega_l = w[0];
	run.omega_r = w[1];
	const std::array<const TerrainMaterial*, kWheels> g{&ground, &ground, &ground, &ground};
	const long n = std::lround(o.duration / o.dt), nw = std::lround(o.window / o.dt);
	PlanarState s;
	DynamicsOutput out;
	Window win[2];
	for (long k = 0; k < n; ++k)
	{
		const double f = std::min(1.0, k * o.dt / o.ramp);
		s = rk4Step(p, s, f * w[0], f * w[1], g, o.dt, &out);
		if (!s.vec().allFinite())
		{
			run.diverging = true;
			break;
		}
		if (k < n - 2 * nw) continue;
		Window& cur = win[k >= n - nw ? 1 : 0];
		cur.v_x += s.v_x;
		cur.v_y += s.v_y;
		cur.yaw_rate += s.yaw_rate;
		++cur.n;
		cur.sliding += std::any_of(out.wheels.begin(), out.wheels.end(),
		                           [](const WheelContact& c) { return c.sliding; });
	}
	judge(o, win[0], win[1], p.wheel_radius * (w[1] - w[0]) / p.track_width, run);
	return run;
}

std::vector<SweepRun> sweepStability(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                     const SweepOptions& o)
{
	std::vector<SweepRun> runs;
	runs.reserve(o.outer_speeds.size() * o.radii.size());
	for (double v : o.outer_speeds)
		for (double radius : o.radii) runs.push_back(runSteadyTurn(p, ground, v, radius, o));
	return runs;
}

double empiricalMinStableRadius(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                double outer_speed, const SweepOptions& o, double tolerance,
                                double max_radius)
{
	return smallestStableRadius(
	    [&](double radius) { return runSteadyTurn(p, ground, outer_speed, radius, o).stable(); },
	    max_radius, tolerance);
}

StabilityComparison compareStability(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                                     double paper_min_radius, const SweepOptions& o,
                                     const TerrainMaterial* assumed)
{
	if (!assumed) assumed = &ground;
	StabilityComparison c;
	c.terrain = ground.name;
	c.assumed_terrain = assumed->name;
	c.outer_speeds = o.outer_speeds;
	c.paper = paper_min_radius;
	for (double v : o.outer_speeds)
	{
		c.empirical.push_back(empiricalMinStableRadius(p, ground, v, o));
		c.derived.push_back(derivedMinStableRadius(p, ground, v));
	}
	c.runs = sweepStability(p, ground, o);
	const StabilityGeometry g = stabilityGeometry(p);
	const bool s_decays = 1.0 - g.mass * g.wheelbase * g.wheelbase / (4 * g.yaw_inertia) > 0;
	std::size_t n_paper = 0, n_derived = 0, n_s = 0, n_assumed = 0;
	for (const SweepRun& r : c.runs)
	{
		const bool derived = steadyTurn(p, ground, r.omega_l, r.omega_r).friction_reserve >= 0;
		c.derived_stable.push_back(derived);
		n_paper += (r.radius >= paper_min_radius) == r.stable();
		n_derived += derived == r.stable();
		n_s += s_decays == r.stable();
		n_assumed +=
		    (steadyTurn(p, *assumed, r.omega_l, r.omega_r).friction_reserve >= 0) == r.stable();
		c.past_peak += r.past_peak;
		c.diverging += r.diverging;
		c.turn_lost += r.turn_lost;
		c.unstable += !r.stable();
	}
	const double n = std::max<std::size_t>(1, c.runs.size());
	c.agreement_paper = n_paper / n;
	c.agreement_derived = n_derived / n;
	c.agreement_s_dynamics = n_s / n;
	c.agreement_derived_assumed = n_assumed / n;
	return c;
}

}  // namespace skidloc::dynamics
