// `skidloc replay`: arguments → PipelineConfig → runReplay() → exit code.

#include "replay_command.h"

#include "config_loading.h"
#include "dds_commands.h"
#include "run_report.h"
#include "signals.h"

#include <skidloc/dds/dds_stages.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/pipeline/mrpt_odometry.h>
#include <skidloc/pipeline/plugins.h>
#include <skidloc/pipeline/run.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace skidloc::app
{
namespace
{
struct ReplayArgs
{
	std::string rawlog, config, robot, out = "out", estimator, plugins, map_poses, mrpt_odometry,
	                                   mrpt_simplemap;
	std::optional<int> scheme;
	bool quiet = false, no_map = false, static_pose = false, dds = false, allow_truncated = false;
	std::size_t max_object_mb = 256;
	double rate = 0, linger = 0;
	DdsArgs dds_args;
};

/** What --mrpt-odometry/--mrpt-simplemap made: an error when nothing could be (no estimates,
 *  unless the run was stopped first), a warning when there were no range observations. */
void reportMrptApps(const ReplayArgs& a, const pipeline::MrptAppsStage& st, bool interrupted)
{
	if (!st.written())
	{
		if (interrupted) return;  // stopped before there was anything to write
		throw std::runtime_error(a.rawlog + ": no skidloc estimates to make " +
		                         (a.mrpt_odometry.empty() ? a.mrpt_simplemap : a.mrpt_odometry) +
		                         " from");
	}
	if (!a.mrpt_simplemap.empty() && st.simplemapStats().frames == 0)
		std::cerr << "skidloc: warning: " << a.rawlog << " has no range observations"
		          << (a.map_poses.empty() ? "" : " within " + a.map_poses + "'s times") << ": "
		          << a.mrpt_simplemap << " is an empty map\n";
	if (!a.mrpt_odometry.empty() && st.odometryStats().observations == 0 &&
	    a.mrpt_simplemap.empty())
		std::cerr << "skidloc: warning: " << a.rawlog
		          << " has no range observations: " << a.mrpt_odometry
		          << " holds the odometry alone (a frame every 0.2 s), with nothing for "
		             "MRPT's mapping apps to match\n";
}

int runReplayCommand(const ReplayArgs& a)
{
	pipeline::loadPlugins(pipeline::splitList(a.plugins));

	pipeline::ReplayOptions opt;
	opt.rawlog = a.rawlog;
	opt.config = loadPipelineConfig(a.config);
	if (!a.robot.empty()) opt.config.robot = io::RobotConfig::load(a.robot);
	pipeline::loadPlugins(opt.config.plugins);
	opt.config.overrideEstimator(a.estimator, a.scheme);
	opt.out_dir = a.out;
	opt.progress = !a.quiet;
	opt.map = !a.no_map;
	opt.static_pose = a.static_pose;
	opt.map_poses = a.map_poses;
	opt.rate = a.rate;
	opt.max_object_mb = a.max_object_mb;
	opt.allow_truncated = a.allow_truncated;
	std::shared_ptr<dds::DdsPublisherStage> pub;
	if (a.dds)
	{
		pub = std::make_shared<dds::DdsPublisherStage>(
		    a.dds_args.resolve(opt.config.dds, opt.config.file), /*flush_timeout=*/5.0);
		opt.stages.push_back(pub);
	}

	std::shared_ptr<pipeline::MrptAppsStage> mrpt_apps;
	if (!a.mrpt_simplemap.empty() || !a.mrpt_odometry.empty())
	{
		mrpt_apps = std::make_shared<pipeline::MrptAppsStage>(pipeline::MrptAppsOutputs{
		    a.rawlog, a.mrpt_odometry, a.mrpt_simplemap, a.map_poses, &stopRequested()});
		opt.stages.push_back(mrpt_apps);
	}
	const auto res = pipeline::runReplay(opt, stopRequested());
	if (pub)
	{
		// Late subscribers get the current alerts from the writers' transient-local history
		// while they live.
		const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.linger);
		while (std::chrono::steady_clock::now() < end && !stopRequested().load())
			std::this_thread::sleep_for(std::chrono::milliseconds(20));
	}
	reportErrorOrWarnings(res);
	if (mrpt_apps) reportMrptApps(a, *mrpt_apps, res.interrupted);
	if (!a.quiet) reportRun("replay", res, a.out);
	return 0;
}
}  // namespace

void addReplayCommand(CLI::App& app)
{
	auto args = std::make_shared<ReplayArgs>();
	auto* cmd = app.add_subcommand(
	    "replay",
	    "Run the estimation pipeline over an MRPT rawlog (streamed: any size, constant "
	    "memory).\nWrites into OUT/: trajectory.tum (TUM: t x y z qx qy qz qw, pose of the body "
	    "frame at G), states.csv (one row per estimate: pose, velocity, covariance, slips, "
	    "gamma, S_hat, measured S, innovations), estimates.rawlog (the input interleaved with "
	    "skidloc::CObservationSkidSteerState), alerts.jsonl (slide alerts), map.ot and map.bt "
	    "(OctoMap of every range observation at the estimated pose), occupancy.csv (per scan: "
	    "occupied voxels around the robot, nearest one) and summary.json (counts, skips, "
	    "events, map statistics, timing).");
	cmd->add_option("--rawlog", args->rawlog, "Input rawlog (.rawlog, plain or gzip)")->required();
	cmd->add_option(
	    "--config", args->config,
	    "Pipeline YAML (robot, estimator, monitor, mapping, the `pipeline:` and `stages:` lists); "
	    "default: config/skidloc.yaml of the data folder "
	    "($SKIDLOC_DATA_DIR, else share/skidloc of the installation, else the source tree)");
	cmd->add_option("--out", args->out, "Output folder (created if missing)")
	    ->capture_default_str();
	cmd->add_option("--robot", args->robot,
	                "Robot description (robot.yaml) replacing the config's `robot:`: the default "
	                "pipeline with another robot");
	cmd->add_option("--estimator", args->estimator,
	                "Estimator class name, overriding the config (e.g. skidloc::WheelOdometry)");
	cmd->add_option(
	    "--plugins", args->plugins,
	    "Comma-separated shared libraries to load first (they may register estimators or "
	    "observation classes)");
	cmd->add_option(
	       "--scheme", args->scheme,
	       "Measurement set of skidloc::SlipAwareEKF (paper §V): 1 = v_Bz = 0 and v_Bx "
	       "without slip, 2 = ... with slip feedback, 3 = all three body velocities with S_hat")
	    ->check(CLI::Range(1, 3));
	cmd->add_flag("--no-map", args->no_map,
	              "Do not build the OctoMap (no map.ot, map.bt, occupancy.csv)");
	cmd->add_flag("--static-pose", args->static_pose,
	              "Map every range observation at the identity pose (data without a motion "
	              "source, e.g. single frames); no motion source is then required");
	cmd->add_option("--map-poses", args->map_poses,
	                "Map with the poses of this TUM trajectory (e.g. ground truth X.gt.tum) "
	                "instead of the estimates")
	    ->check(CLI::ExistingFile)
	    ->excludes("--static-pose");
	cmd->add_option(
	    "--mrpt-odometry", args->mrpt_odometry,
	    "Also write this actions/sensory-frames rawlog for MRPT's apps (icp-slam, "
	    "pf-localization, rbpf-slam): per range observation, a CActionRobotMovement2D with the "
	    "estimated pose change since the previous one and its covariance, then the "
	    "observation (with --estimator skidloc::WheelOdometry: the raw wheel odometry)");
	cmd->add_option("--mrpt-simplemap", args->mrpt_simplemap,
	                "Also write the range observations as an MRPT simple map (F.simplemap, what "
	                "pf-localization's map_file reads), at the poses the OctoMap uses: the "
	                "estimates, or --map-poses' (e.g. the ground truth)");
	cmd->add_flag("--dds", args->dds,
	              "Publish every estimate (nav_msgs/Odometry on rt/skidloc/odom, "
	              "geometry_msgs/PoseStamped on rt/skidloc/pose) and slide alert "
	              "(skidloc_msgs/SlideAlert on rt/skidloc/slide_alert) over DDS");
	cmd->add_option("--rate", args->rate,
	                "Pace to the data's time: 1 = real time, 2 = twice as fast; 0 (default) = as "
	                "fast as possible")
	    ->check(CLI::NonNegativeNumber);
	cmd->add_option("--linger", args->linger,
	                "With --dds: keep publishing this long after the end [s], so that late "
	                "subscribers still get the current alerts (transient-local)")
	    ->check(CLI::NonNegativeNumber);
	cmd->add_option("--max-object-mb", args->max_object_mb,
	                "Memory one rawlog object may take while it is read [MB]: a larger one (a "
	                "corrupt length field) is an error naming its index")
	    ->capture_default_str()
	    ->check(CLI::Range(1, 1 << 20));
	cmd->add_flag("--allow-truncated", args->allow_truncated,
	              "A rawlog that ends early (a gzip file without the end of its stream, an "
	              "object cut short) is replayed up to there with a warning and summary.json "
	              "\"status\": \"truncated\" (default: an error)");
	args->dds_args.addOptions(cmd);
	cmd->add_flag("--quiet", args->quiet, "No progress or summary line on stderr");
	cmd->callback([args]() { throw ExitCode{runReplayCommand(*args)}; });
}

}  // namespace skidloc::app
