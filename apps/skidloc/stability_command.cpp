// `skidloc stability`: the robot's stability numbers of paper §IV-B, the condition derived
// again from the corrected (26), and (--empirical) the simulator's boundary.

#include "stability_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/dynamics/stability.h>
#include <skidloc/dynamics/stability_sweep.h>
#include <skidloc/dynamics/steady_turn.h>
#include <skidloc/eval/stability_report.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace skidloc::app
{
namespace
{
using nlohmann::ordered_json;

struct StabilityArgs
{
	RobotChoice robot;
	std::optional<double> wl, wr;
	std::string terrains = "concrete,grass,gravel,sand", assumed = "concrete";
	std::vector<double> speeds{0.3, 0.6, 0.9, 1.2, 1.5};
	bool empirical = false, json = false;
	std::string csv, plot;
};

ordered_json finiteOrNull(double x)
{
	return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr);
}

std::vector<dynamics::TerrainMaterial> materials(const std::string& list)
{
	const auto all = dynamics::builtinMaterials();
	std::vector<dynamics::TerrainMaterial> out;
	std::stringstream ss(list);
	for (std::string name; std::getline(ss, name, ',');)
	{
		const auto it = all.find(name);
		if (it == all.end())
			throw std::runtime_error("--terrain: unknown material '" + name +
			                         "' (concrete, grass, gravel, sand)");
		out.push_back(it->second);
	}
	if (out.empty()) throw std::runtime_error("--terrain: no material given");
	return out;
}

ordered_json robotJson(const io::RobotConfig& r)
{
	return {{"wheel_radius", r.wheel_radius},
	        {"track_width", r.track_width},
	        {"wheelbase", r.wheelbase},
	        {"mass", r.mass},
	        {"yaw_inertia", r.yaw_inertia},
	        {"mass_centre_x", r.mass_centre_x},
	        {"max_wheel_speed", r.max_wheel_speed},
	        {"s_model", {{"a1", r.s_model.a1}, {"a2", r.s_model.a2}, {"a3", r.s_model.a3}}},
	        {"gravity", r.dynamicsParams().gravity}};
}

/** The derived condition: the S dynamics' verdict and the friction-peak boundaries. */
ordered_json derivedJson(const StabilityArgs& a, const io::RobotConfig& r,
                         const std::vector<dynamics::TerrainMaterial>& ms)
{
	const double factor = 1.0 - r.mass * r.wheelbase * r.wheelbase / (4 * r.yaw_inertia);
	ordered_json d;
	d["s_dynamics_no_slip_factor"] = factor;  // rate = (g K_y v2/2)·factor
	d["s_decays_in_every_turn"] = factor > 0;
	d["outer_speeds"] = a.speeds;
	for (const auto& m : ms)
	{
		ordered_json radii = ordered_json::array();
		for (double v : a.speeds)
			radii.push_back(
			    finiteOrNull(dynamics::derivedMinStableRadius(r.dynamicsParams(), m, v)));
		d["min_stable_radius"][m.name] = radii;
	}
	return d;
}

ordered_json turnJson(const StabilityArgs& a, const io::RobotConfig& r,
                      const dynamics::StabilityGeometry& g,
                      const std::vector<dynamics::TerrainMaterial>& ms)
{
	constexpr double rpm = 2 * M_PI / 60;
	const double wl = *a.wl * rpm, wr = *a.wr * rpm;
	const auto p = dynamics::predictTurn(g, r.s_model, wl, wr);
	ordered_json j;
	j["wheel_speeds_rpm"] = {{"left", *a.wl}, {"right", *a.wr}};
	j["turning_radius"] = finiteOrNull(p.turning_radius);
	j["gamma"] = p.gamma;
	j["S_hat"] = p.s_hat;
	j["stable"] = p.stable;
	for (const auto& m : ms)
	{
		const auto t = dynamics::steadyTurn(r.dynamicsParams(), m, wl, wr);
		j["derived_turn"][m.name] = {{"v_x", t.v_x},
		                             {"yaw_rate", t.yaw_rate},
		                             {"S", finiteOrNull(t.S)},
		                             {"friction_reserve", t.friction_reserve},
		                             {"stable", t.friction_reserve >= 0}};
	}
	return j;
}

ordered_json empiricalJson(const StabilityArgs& a, const io::RobotConfig& r, double r_min,
                           const std::vector<dynamics::TerrainMaterial>& ms)
{
	dynamics::SweepOptions o;
	o.outer_speeds = a.speeds;
	const auto assumed = materials(a.assumed).front();
	std::vector<dynamics::StabilityComparison> cs;
	for (const auto& m : ms)
		cs.push_back(dynamics::compareStability(r.dynamicsParams(), m, r_min, o, &assumed));
	ordered_json e;
	e["outer_speeds"] = a.speeds;
	e["radii"] = o.radii;
	for (const auto& c : cs)
	{
		ordered_json radii = ordered_json::array();
		for (double x : c.empirical) radii.push_back(finiteOrNull(x));
		e["terrains"][c.terrain] = {
		    {"min_stable_radius", radii},
		    {"agreement",
		     {{"paper", c.agreement_paper},
		      {"derived", c.agreement_derived},
		      {"derived_assuming_" + c.assumed_terrain, c.agreement_derived_assumed},
		      {"s_dynamics", c.agreement_s_dynamics}}},
		    {"runs", c.runs.size()},
		    {"unstable",
		     {{"total", c.unstable},
		      {"past_peak", c.past_peak},
		      {"diverging", c.diverging},
		      {"turn_lost", c.turn_lost}}}};
	}
	if (!a.csv.empty()) eval::writeStabilityCsv(cs, a.csv);
	if (!a.plot.empty())
		eval::writeStabilityMap(cs,
		                        "Skid motion stability of the simulated robot: runs, boundary, "
		                        "(31) and the derived condition",
		                        a.plot);
	return e;
}

void printBoundaries(const ordered_json& by_terrain, const std::vector<double>& speeds,
                     const char* what)
{
	std::printf("%s [m], by outer wheels' rim speed:\n  %-10s", what, "terrain");
	for (double v : speeds) std::printf(" %7.2f", v);
	std::printf(" m/s\n");
	for (const auto& [name, radii] : by_terrain.items())
	{
		std::printf("  %-10s", name.c_str());
		for (const auto& x :
		     radii.contains("min_stable_radius") ? radii["min_stable_radius"] : radii)
			x.is_null() ? std::printf("    none") : std::printf(" %7.3f", x.get<double>());
		std::printf("\n");
	}
}

void printText(const StabilityArgs& a, const ordered_json& j)
{
	const auto& rb = j["robot"];
	std::printf(
	    "robot: r = %.4g m, W = %.4g m, L = %.4g m, m = %.4g kg, I_G = %.4g kg m^2, "
	    "x_c = %.4g m\n",
	    rb["wheel_radius"].get<double>(), rb["track_width"].get<double>(),
	    rb["wheelbase"].get<double>(), rb["mass"].get<double>(), rb["yaw_inertia"].get<double>(),
	    rb["mass_centre_x"].get<double>());
	std::printf("a_I = 1 + m(W^2 + L^2)/(4 I_G)          = %.4f\n", j["a_I"].get<double>());
	std::printf("minimum stable turning radius (31)     = %.4f m (as printed)\n",
	            j["min_stable_turning_radius"].get<double>());
	const auto& d = j["derived"];
	std::printf(
	    "derived S dynamics without slip: rate = (g K_y v2/2)(1 - m L^2/(4 I_G)), "
	    "1 - m L^2/(4 I_G) = %.4f: %s\n",
	    d["s_dynamics_no_slip_factor"].get<double>(),
	    d["s_decays_in_every_turn"].get<bool>() ? "S decays in every turn (no radius limit)"
	                                            : "S grows in every turn");
	printBoundaries(d["min_stable_radius"], a.speeds,
	                "derived condition (every wheel within its friction peak in the steady turn): "
	                "smallest stable no-slip radius");
	if (j.contains("empirical"))
	{
		const auto& e = j["empirical"]["terrains"];
		printBoundaries(e, a.speeds, "simulator (--empirical): smallest stable no-slip radius");
		std::printf("agreement with the simulator's runs (share classified alike):\n");
		for (const auto& [name, t] : e.items())
			std::printf(
			    "  %-10s (31) %5.1f %%, derived %5.1f %% (assuming %s: %5.1f %%), S "
			    "dynamics alone %5.1f %% (%zu runs, %zu unstable)\n",
			    name.c_str(), 100 * t["agreement"]["paper"].get<double>(),
			    100 * t["agreement"]["derived"].get<double>(), a.assumed.c_str(),
			    100 * t["agreement"]["derived_assuming_" + a.assumed].get<double>(),
			    100 * t["agreement"]["s_dynamics"].get<double>(), t["runs"].get<std::size_t>(),
			    t["unstable"]["total"].get<std::size_t>());
	}
	if (!a.wl) return;
	const auto& t = j;
	if (t["turning_radius"].is_null())
		std::printf("turning radius at %.1f/%.1f rpm       = straight line\n", *a.wl, *a.wr);
	else
		std::printf("turning radius at %.1f/%.1f rpm       = %.4f m (%s, no slip)\n", *a.wl, *a.wr,
		            std::abs(t["turning_radius"].get<double>()),
		            t["turning_radius"].get<double>() > 0 ? "left" : "right");
	std::printf("gamma (9)                              = %.4f\n", t["gamma"].get<double>());
	std::printf("S_hat(gamma) (10)                      = %.4f m\n", t["S_hat"].get<double>());
	std::printf("stable by (31)                         = %s\n",
	            t["stable"].get<bool>() ? "yes" : "NO");
	for (const auto& [name, s] : t["derived_turn"].items())
		std::printf(
		    "derived on %-10s: v_x %.3f m/s, yaw rate %.3f rad/s, friction reserve %.3f: "
		    "%s\n",
		    name.c_str(), s["v_x"].get<double>(), s["yaw_rate"].get<double>(),
		    s["friction_reserve"].get<double>(), s["stable"].get<bool>() ? "stable" : "NOT");
}

int runStability(const StabilityArgs& a)
{
	if (a.wl.has_value() != a.wr.has_value())
		throw std::runtime_error("give both --wl and --wr (wheel speeds in rpm), or neither");
	if ((!a.csv.empty() || !a.plot.empty()) && !a.empirical)
		throw std::runtime_error("--csv and --plot need --empirical");
	const auto r = a.robot.load();
	for (double v : a.speeds)
		if (!(v > 0 && v <= r.max_wheel_speed * r.wheel_radius))
			throw std::runtime_error("--speeds: " + std::to_string(v) +
			                         " m/s is not in (0, max_wheel_speed * wheel_radius = " +
			                         std::to_string(r.max_wheel_speed * r.wheel_radius) + "]");
	const auto ms = materials(a.terrains);
	const dynamics::StabilityGeometry g{r.wheel_radius, r.track_width, r.wheelbase, r.mass,
	                                    r.yaw_inertia};
	ordered_json j;
	j["robot"] = robotJson(r);
	j["a_I"] = dynamics::aI(g);
	j["min_stable_turning_radius"] = dynamics::minStableTurningRadius(g);
	j["derived"] = derivedJson(a, r, ms);
	if (a.empirical) j["empirical"] = empiricalJson(a, r, dynamics::minStableTurningRadius(g), ms);
	if (a.wl) j.update(turnJson(a, r, g, ms));  // the turn's keys at the top, as before
	if (a.json)
		std::cout << j.dump(2) << "\n";
	else
		printText(a, j);
	return 0;
}
}  // namespace

void addStabilityCommand(CLI::App& app)
{
	auto a = std::make_shared<StabilityArgs>();
	auto* cmd = app.add_subcommand(
	    "stability",
	    "Skid motion stability of the robot (paper §IV-B): a_I and the minimum stable turning "
	    "radius of eq. (31) as printed; the condition derived again from the corrected (26) "
	    "(docs/equations.md): the S dynamics' verdict and, per terrain, the smallest no-slip "
	    "radius whose steady turn keeps every wheel within its friction peak; with --empirical "
	    "the simulator's boundary and how well each condition predicts its runs; with --wl and "
	    "--wr one turn.");
	a->robot.addOptions(cmd);
	cmd->add_option("--wl", a->wl, "Left wheel speed [rpm]");
	cmd->add_option("--wr", a->wr, "Right wheel speed [rpm]");
	cmd->add_option("--terrain", a->terrains,
	                "Comma-separated built-in materials for the derived condition and the "
	                "sweep (concrete, grass, gravel, sand)")
	    ->capture_default_str();
	cmd->add_option("--assume-terrain", a->assumed,
	                "With --empirical: also score the derived condition evaluated with this "
	                "material's friction on every terrain (as the slide monitor, which assumes "
	                "monitor.stability_terrain, does)")
	    ->capture_default_str();
	cmd->add_option("--speeds", a->speeds,
	                "Comma-separated rim speeds of the outer wheels [m/s] at which boundaries "
	                "are given and the sweep runs (default 0.3,0.6,0.9,1.2,1.5)")
	    ->delimiter(',');
	cmd->add_flag("--empirical", a->empirical,
	              "Run the stability sweep with the simulator's dynamics: steady wheel-speed "
	              "pairs from pivot turns to 10 m radius at each speed, each judged unstable if "
	              "a wheel stays past its friction peak, S or v_y keep drifting, or the yaw "
	              "rate falls below half the commanded (docs/results.md)");
	cmd->add_option("--csv", a->csv, "With --empirical: write every run of the sweep as CSV");
	cmd->add_option("--plot", a->plot,
	                "With --empirical: write the stability map (PNG): runs, the simulator's "
	                "boundary, (31) and the derived condition, one panel per terrain");
	cmd->add_flag("--json", a->json,
	              "Print one JSON object instead of text (with the robot inputs used)");
	cmd->callback([a]() { throw ExitCode{runStability(*a)}; });
}

}  // namespace skidloc::app
