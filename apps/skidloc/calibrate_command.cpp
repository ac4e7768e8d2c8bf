// `skidloc calibrate`: rawlog + prior robot → calibrated robot.yaml (and a plot, or JSON).

#include "calibrate_command.h"

#include "config_loading.h"
#include "signals.h"

#include <skidloc/io/atomic_file.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/pipeline/calibration_run.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
struct CalibrateArgs
{
	std::string rawlog, config, robot, out, plot;
	bool json = false;
};

nlohmann::ordered_json toJson(const pipeline::CalibratedParameter& p)
{
	return {{"value", p.value},         {"std", p.std},         {"prior", p.prior},
	        {"prior_std", p.prior_std}, {"samples", p.samples}, {"observable", p.observable}};
}

int runCalibrate(const CalibrateArgs& a)
{
	pipeline::CalibrationOptions o;
	o.rawlog = a.rawlog;
	o.config = loadPipelineConfig(a.config);
	if (!a.robot.empty()) o.config.robot = io::RobotConfig::load(a.robot);
	// The run's outputs go to a scratch folder beside the result, removed afterwards.
	const auto dir = std::filesystem::absolute(a.out).parent_path();
	std::string work = (dir / ".skidloc-calibrate-XXXXXX").string();
	if (!::mkdtemp(work.data())) throw std::runtime_error("cannot write in '" + dir.string() + "'");
	o.work_dir = work;
	struct Cleanup
	{
		std::string d;
		~Cleanup() { std::filesystem::remove_all(d); }
	} cleanup{work};

	const auto r = pipeline::calibrate(o, stopRequested());
	if (stopRequested()) return 130;  // interrupted: nothing written under a final name
	io::AtomicFile f(a.out);
	f.stream() << r.robot.toYaml(pipeline::calibrationHeader(r, a.rawlog));
	if (!a.plot.empty()) pipeline::plotCalibration(r, a.plot);
	f.commit();
	for (const auto& w : r.warnings) std::cerr << "skidloc: warning: " << w << "\n";
	if (a.json)
	{
		nlohmann::ordered_json j;
		j["out"] = a.out;
		j["s0"] = toJson(r.s0);
		j["s1"] = toJson(r.s1);
		j["wheel_scale"] = toJson(r.wheel_scale);
		j["effective_track_width"] = toJson(r.track_width);
		j["s_model"] = {
		    {"a1", r.robot.s_model.a1}, {"a2", r.robot.s_model.a2}, {"a3", r.robot.s_model.a3}};
		j["wheel_radius"] = r.robot.wheel_radius;
		j["residual_rms"] = r.residual_rms;
		j["residual_samples"] = r.residual_n;
		j["gamma_median"] = r.gamma_median;
		j["duration"] = r.duration;
		j["warnings"] = r.warnings;
		std::cout << j.dump(2) << "\n";
	}
	else
		std::cout << pipeline::calibrationHeader(r, a.rawlog) << "# written to " << a.out << "\n";
	return 0;
}
}  // namespace

void addCalibrateCommand(CLI::App& app)
{
	auto a = std::make_shared<CalibrateArgs>();
	auto* cmd = app.add_subcommand(
	    "calibrate",
	    "Learn this robot's S_hat(gamma) (eq. 10, through its values at gamma = 0 and |gamma| = "
	    "1), its effective wheel radius and its effective track width (the one wheel odometry's "
	    "yaw rate needs) from a rawlog with an IMU and wheel encoders, without "
	    "ground truth (the online calibration of SlipAwareEKF run over the log), and write a "
	    "robot.yaml that replay and live load as they are. What the data cannot tell (no "
	    "turning, no turning at several turn ratios) keeps the prior, and says so.");
	cmd->add_option("--rawlog", a->rawlog, "Input rawlog with IMU and wheel data")->required();
	cmd->add_option("--config", a->config,
	                "Pipeline YAML (its estimator parameters); default: config/skidloc.yaml");
	cmd->add_option("--robot", a->robot,
	                "The prior robot description (default: the config's robot)");
	cmd->add_option("--out", a->out, "The calibrated robot.yaml to write")->required();
	cmd->add_option("--plot", a->plot,
	                "Write a PNG: S measured against gamma, the calibrated law and its band");
	cmd->add_flag("--json", a->json, "Print one JSON object");
	cmd->callback([a]() { throw ExitCode{runCalibrate(*a)}; });
}
}  // namespace skidloc::app
