// `skidloc geometry`: rawlog (+ reference) → the effective geometry its data imply, no filter.

#include "geometry_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/eval/effective_geometry.h>
#include <skidloc/pipeline/motion_log.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
struct GeometryArgs
{
	RobotChoice robot;
	std::string rawlog, gt;
	double window = 1.0;
	bool json = false;
};

nlohmann::ordered_json toJson(const eval::GeometryEstimate& g)
{
	return {{"value", g.value}, {"p10", g.p10}, {"p90", g.p90}, {"windows", g.windows}};
}

int runGeometry(const GeometryArgs& a)
{
	const auto robot = a.robot.load();
	const auto log = pipeline::readMotionLog(a.rawlog, robot);
	const auto ref = a.gt.empty() ? std::vector<io::StampedPose>{} : io::readTum(a.gt);
	eval::GeometryOptions o;
	o.window = a.window;
	const auto g = eval::effectiveGeometry(log.imu, log.wheels, ref, robot, o);
	if (a.json)
	{
		nlohmann::ordered_json j;
		j["track_width"] = robot.track_width;
		j["wheel_radius"] = robot.wheel_radius;
		j["effective_track_width_gyro"] = toJson(g.track_width_gyro);
		if (!ref.empty())
		{
			j["effective_track_width_reference"] = toJson(g.track_width_reference);
			j["effective_wheel_radius_reference"] = toJson(g.wheel_radius_reference);
			j["skipped_windows"] = g.skipped_windows;
			const auto& c = g.reference_clock;
			j["reference_time_offset"] = c.offset;
			j["reference_time_offset_correlation"] = std::isfinite(c.correlation)
			                                             ? nlohmann::ordered_json(c.correlation)
			                                             : nlohmann::ordered_json(nullptr);
			j["reference_time_offset_source"] = c.source();
		}
		std::cout << j.dump(2) << "\n";
		return 0;
	}
	const auto line = [](const char* what, const eval::GeometryEstimate& e, double nominal)
	{
		std::printf(
		    "%-38s %7.3f m  (%.2f x robot.yaml's; windows %zu, single windows %.3f to "
		    "%.3f)\n",
		    what, e.value, e.value / nominal, e.windows, e.p10, e.p90);
	};
	line("effective track width, gyro:", g.track_width_gyro, robot.track_width);
	if (!ref.empty())
	{
		line("effective track width, reference:", g.track_width_reference, robot.track_width);
		line("effective wheel radius, reference:", g.wheel_radius_reference, robot.wheel_radius);
		std::printf(
		    "(%zu windows left out: reference gaps or jumps; the reference's stamps moved "
		    "by %+.3f s to the gyro's clock%s)\n",
		    g.skipped_windows, g.reference_clock.offset,
		    g.reference_clock.estimated ? "" : ": not estimated, too little turning");
	}
	return 0;
}
}  // namespace

void addGeometryCommand(CLI::App& app)
{
	auto a = std::make_shared<GeometryArgs>();
	auto* cmd = app.add_subcommand(
	    "geometry",
	    "What a drive's data imply of the robot's effective geometry, without a filter: the "
	    "effective track width from the gyro against the wheels (k r (w_R - w_L) = W_e yaw "
	    "rate), and with --gt, the track width and the effective wheel radius from the "
	    "reference; least squares over windows of --window seconds. The yardstick for "
	    "`skidloc calibrate` on real drives.");
	cmd->add_option("--rawlog", a->rawlog, "Input rawlog (IMU and wheels)")->required();
	cmd->add_option("--gt", a->gt, "Reference trajectory (TUM)");
	a->robot.addOptions(cmd);
	cmd->add_option("--window", a->window, "Window [s]")->capture_default_str();
	cmd->add_flag("--json", a->json, "Print one JSON object");
	cmd->callback([a]() { throw ExitCode{runGeometry(*a)}; });
}

}  // namespace skidloc::app
