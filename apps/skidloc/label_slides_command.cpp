// `skidloc label-slides`: reference + rawlog + robot → X.slides.json (what `eval --slides` reads).

#include "label_slides_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/eval/slide_labeller.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/motion_log.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
struct LabelArgs
{
	RobotChoice robot;
	std::string gt, rawlog, out;
	eval::SlideLabelOptions o;
	std::string time_offset = "auto";
	bool quiet = false;
};

/** --time-offset: auto (NaN: estimated) or seconds. */
double parseTimeOffset(const std::string& v)
{
	if (v == "auto") return NAN;
	std::size_t used = 0;
	double x = NAN;
	try
	{
		x = std::stod(v, &used);
	}
	catch (const std::exception&)
	{
	}
	if (used != v.size() || !std::isfinite(x))
		throw io::ConfigError("--time-offset: expected auto or seconds, got '" + v + "'");
	return x;
}

int runLabel(const LabelArgs& a)
{
	auto o = a.o;
	o.time_offset = parseTimeOffset(a.time_offset);  // before the rawlog is read
	const auto robot = a.robot.load();
	const auto log = pipeline::readMotionLog(a.rawlog, robot);
	const auto ref = io::readTum(a.gt);
	const auto l = eval::labelSlides(ref, log.imu, log.wheels, robot, o, a.gt);
	io::writeFileAtomically(a.out, l.toJson(o).dump(2) + "\n");
	if (!a.quiet)
		std::fprintf(stderr,
		             "[label-slides] %zu slides (%.1f s) over %.0f s labelled; %zu gaps and %zu "
		             "jumps of the reference skipped (%.1f s); its stamps moved by %+.3f s (%s); "
		             "reference noise %.3f m/s, margin %.3f m/s; S_hat %.3f m at gamma 0, %.3f m "
		             "at 1 (%s); wrote %s\n",
		             l.slides.size(), l.sliding_time, l.labelled_time, l.gaps, l.jumps,
		             l.skipped_time, l.time_offset, l.time_offset_source.c_str(), l.noise_std,
		             l.margin_used, l.model(0.0), l.model(1.0), l.model.source.c_str(),
		             a.out.c_str());
	return 0;
}
}  // namespace

void addLabelSlidesCommand(CLI::App& app)
{
	auto a = std::make_shared<LabelArgs>();
	auto* cmd = app.add_subcommand(
	    "label-slides",
	    "Label the slides of a drive from its reference trajectory: where the body's lateral "
	    "velocity (the reference, smoothed) leaves what the robot's kinematics allow, "
	    "-S_hat(gamma) yaw_rate (eq. 3, 8-10: eq. 10 fitted to the reference's own turns with "
	    "the slides left out, or the robot file's s_model with --robot-kinematics), by more "
	    "than the margin for longer than the minimum duration. Reference gaps and jumps are "
	    "skipped and counted. Writes X.slides.json, which `eval --slides` reads "
	    "(docs/howto-slide-alerts.md).");
	cmd->add_option("--gt", a->gt, "Reference trajectory (TUM)")->required();
	cmd->add_option("--rawlog", a->rawlog, "The drive's rawlog (wheels, IMU)")->required();
	a->robot.addOptions(cmd);
	cmd->add_option("--out", a->out, "Output X.slides.json")->required();
	cmd->add_option("--smoothing", a->o.smoothing, "Half-width of the reference's local fit [s]")
	    ->capture_default_str();
	cmd->add_option("--margin", a->o.margin, "Lateral speed beyond the model that is a slide [m/s]")
	    ->capture_default_str();
	cmd->add_option("--noise-factor", a->o.noise_factor,
	                "The margin is at least this many sigma of the reference's own noise")
	    ->capture_default_str();
	cmd->add_option("--min-duration", a->o.min_duration, "Shortest slide [s]")
	    ->capture_default_str();
	cmd->add_option("--max-gap", a->o.max_gap, "A longer reference gap is skipped [s]")
	    ->capture_default_str();
	cmd->add_option("--max-speed", a->o.max_speed,
	                "Faster between two reference poses is a jump, skipped [m/s] ...")
	    ->capture_default_str();
	cmd->add_option("--max-jump", a->o.max_jump, "... if it also moves further than this [m]")
	    ->capture_default_str();
	cmd->add_option(
	       "--time-offset", a->time_offset,
	       "Added to the reference's stamps to put them on the rawlog's clock [s], or auto: "
	       "the shift that best aligns its yaw rate with the gyro's (a reference's "
	       "latency)")
	    ->capture_default_str();
	cmd->add_option("--max-time-offset", a->o.max_time_offset,
	                "A shift beyond this (looked for up to twice as far, at least 10 s) is "
	                "another time base: an error [s]")
	    ->check(CLI::Range(0.01, 30.0))
	    ->capture_default_str();
	cmd->add_flag("!--robot-kinematics", a->o.fit_kinematics,
	              "Compare with the robot file's s_model, not (10) fitted to the reference's own "
	              "turns (the default; the slides are left out of the fit)");
	cmd->add_flag("--quiet", a->quiet, "No summary on stderr");
	cmd->callback([a]() { throw ExitCode{runLabel(*a)}; });
}

}  // namespace skidloc::app
