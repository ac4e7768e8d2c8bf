// `skidloc stability`: the robot's stability numbers of paper §IV-B.

#include "stability_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/dynamics/stability.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace skidloc::app
{
namespace
{
struct StabilityArgs
{
	RobotChoice robot;
	std::optional<double> wl, wr;
	bool json = false;
};

int runStability(const StabilityArgs& a)
{
	if (a.wl.has_value() != a.wr.has_value())
		throw std::runtime_error("give both --wl and --wr (wheel speeds in rpm), or neither");
	const auto r = a.robot.load();
	const dynamics::StabilityGeometry g{r.wheel_radius, r.track_width, r.wheelbase, r.mass,
	                                    r.yaw_inertia};
	nlohmann::ordered_json j;
	j["a_I"] = dynamics::aI(g);
	j["min_stable_turning_radius"] = dynamics::minStableTurningRadius(g);
	if (a.wl)
	{
		constexpr double rpm = 2 * M_PI / 60;
		const auto p = dynamics::predictTurn(g, r.s_model, *a.wl * rpm, *a.wr * rpm);
		j["wheel_speeds_rpm"] = {{"left", *a.wl}, {"right", *a.wr}};
		j["turning_radius"] = std::isfinite(p.turning_radius)
		                          ? nlohmann::ordered_json(p.turning_radius)
		                          : nlohmann::ordered_json(nullptr);
		j["gamma"] = p.gamma;
		j["S_hat"] = p.s_hat;
		j["stable"] = p.stable;
	}
	if (a.json)
	{
		std::cout << j.dump(2) << "\n";
		return 0;
	}
	std::printf("a_I = 1 + m(W^2 + L^2)/(4 I_G)          = %.4f\n", j["a_I"].get<double>());
	std::printf("minimum stable turning radius (31)     = %.4f m\n",
	            j["min_stable_turning_radius"].get<double>());
	if (a.wl)
	{
		const auto& t = j["turning_radius"];
		if (t.is_null())
			std::printf("turning radius at %.1f/%.1f rpm       = straight line\n", *a.wl, *a.wr);
		else
			std::printf("turning radius at %.1f/%.1f rpm       = %.4f m (%s, no slip)\n", *a.wl,
			            *a.wr, std::abs(t.get<double>()), t.get<double>() > 0 ? "left" : "right");
		std::printf("gamma (9)                              = %.4f\n", j["gamma"].get<double>());
		std::printf("S_hat(gamma) (10)                      = %.4f m\n", j["S_hat"].get<double>());
		std::printf("stable by (31)                         = %s\n",
		            j["stable"].get<bool>() ? "yes" : "NO");
	}
	return 0;
}
}  // namespace

void addStabilityCommand(CLI::App& app)
{
	auto a = std::make_shared<StabilityArgs>();
	auto* cmd = app.add_subcommand(
	    "stability",
	    "Print a_I and the minimum stable turning radius of eq. (31) for the robot; with --wl "
	    "and --wr also the predicted turning radius, S_hat(gamma) and whether that turn is "
	    "stable.");
	a->robot.addOptions(cmd);
	cmd->add_option("--wl", a->wl, "Left wheel speed [rpm]");
	cmd->add_option("--wr", a->wr, "Right wheel speed [rpm]");
	cmd->add_flag("--json", a->json, "Print one JSON object instead of text");
	cmd->callback([a]() { throw ExitCode{runStability(*a)}; });
}

}  // namespace skidloc::app
