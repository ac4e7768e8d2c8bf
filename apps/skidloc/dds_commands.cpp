// `skidloc play`, `skidloc live`, `skidloc echo`: skidloc over DDS (ROS 2 wire-compatible).

#include "dds_commands.h"

#include "config_loading.h"
#include "run_report.h"

#include "signals.h"

#include <skidloc/dds/dds_stages.h>
#include <skidloc/dds/rawlog_player.h>
#include <skidloc/dds/sensor_io.h>
#include <skidloc/dds/state_publisher.h>
#include <skidloc/dds/topic_echo.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/pipeline/plugins.h>
#include <skidloc/pipeline/run.h>

#include <mrpt/obs/CObservation.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace skidloc::app
{
namespace
{
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------- play
struct PlayArgs
{
	std::string rawlog, config, sent_log;
	double rate = 1.0, wait = 10.0, from = 0.0;
	int subscribers = 1;
	DdsArgs dds;
};

int runPlay(const PlayArgs& a)
{
	const auto cfg = loadPipelineConfig(a.config);
	const auto opt = a.dds.resolve(cfg.dds, cfg.file);
	dds::SensorPublisher pub(opt, cfg.robot.encoder_ticks_per_rev);
	if (!pub.waitForSubscribers(a.wait, a.subscribers))
		std::cerr << "[play] fewer than " << a.subscribers << " subscriber(s) on " << opt.topic_imu
		          << " and " << opt.topic_joints << " after " << a.wait
		          << " s: publishing anyway\n";
	dds::PlayOptions po;
	po.rate = a.rate;
	po.from = a.from;
	po.sent_log = a.sent_log;
	const bool stopped = dds::playRawlog(pub, a.rawlog, po, stopRequested());
	const bool acked = pub.flush(5.0);
	std::cerr << "[play] " << pub.published() << " samples published"
	          << (stopped ? " (interrupted)" : "") << (acked ? "" : "; not all acknowledged")
	          << "\n";
	return 0;
}

// ---------------------------------------------------------------------------------- live
struct LiveArgs
{
	std::string config, out = "out/live", estimator, plugins;
	std::optional<int> scheme;
	bool no_map = false, quiet = false;
	double idle_exit = 0;
	DdsArgs dds;
};

/** replay's pipeline on a DdsSource, with replay's outputs, summary.json and messages. */
int runLive(const LiveArgs& a)
{
	pipeline::loadPlugins(pipeline::splitList(a.plugins));
	pipeline::PipelineOptions opt;
	opt.config = loadPipelineConfig(a.config);
	pipeline::loadPlugins(opt.config.plugins);
	opt.config.overrideEstimator(a.estimator, a.scheme);
	opt.out_dir = a.out;
	opt.map = !a.no_map;
	dds::DdsSourceOptions so;
	so.dds = a.dds.resolve(opt.config.dds, opt.config.file);
	so.encoder_ticks_per_rev = opt.config.robot.encoder_ticks_per_rev;
	so.idle_exit = a.idle_exit;
	so.quiet = a.quiet;
	opt.stages.push_back(std::make_shared<dds::DdsPublisherStage>(so.dds, /*flush_timeout=*/2.0));
	dds::DdsSource source(so);

	const auto res = pipeline::runPipeline(source, opt, stopRequested());
	reportErrorOrWarnings(res);
	if (!a.quiet) reportRun("live", res, a.out);
	return 0;
}

// ---------------------------------------------------------------------------------- echo
struct EchoArgs
{
	std::string topic, config;
	long count = 0;
	double timeout = 0, discover = 0;
	DdsArgs dds;
};

int runEcho(const EchoArgs& a)
{
	const auto cfg = loadPipelineConfig(a.config);
	const auto opt = a.dds.resolve(cfg.dds, cfg.file);
	if (a.discover > 0)
	{
		for (const auto& e : dds::discoverEndpoints(opt, a.discover))
			std::cout
			    << nlohmann::json{{"topic", e.topic}, {"type", e.type}, {"kind", e.kind}}.dump()
			    << std::endl;
		return 0;
	}
	if (a.topic.empty())
		throw std::runtime_error("echo: --topic odom|pose|alerts|calibration is required");
	std::mutex m;
	std::condition_variable cv;
	long received = 0;
	dds::TopicEcho echo(opt, a.topic,
	                    [&](const nlohmann::json& j)
	                    {
		                    std::lock_guard<std::mutex> l(m);
		                    if (a.count > 0 && received >= a.count) return;
		                    std::cout << j.dump() << "\n" << std::flush;
		                    ++received;
		                    cv.notify_one();
	                    });
	const auto end = Clock::now() + std::chrono::duration<double>(a.timeout > 0 ? a.timeout : 1e9);
	std::unique_lock<std::mutex> l(m);
	while (!stopRequested().load() && !(a.count > 0 && received >= a.count) && Clock::now() < end)
		cv.wait_for(l, std::chrono::milliseconds(50));
	return (a.count > 0 && received < a.count && !stopRequested().load()) ? 3 : 0;
}
}  // namespace

void DdsArgs::addOptions(CLI::App* cmd)
{
	cmd->add_option("--dds-profile", profile,
	                "Fast DDS XML profiles, loaded explicitly (default: the config's dds.profile, "
	                "else config/dds/loopback.xml: loopback only)");
	cmd->add_option("--domain", domain,
	                "DDS domain id (default: the config's, else $ROS_DOMAIN_ID, else 0)")
	    ->check(CLI::Range(0, 232));
	cmd->add_option("--robot-id", robot_id, "Key of the slide alerts (default: skidloc)");
}

dds::DdsOptions DdsArgs::resolve(const mrpt::containers::yaml& section,
                                 const std::string& file) const
{
	dds::DdsOptions o = dds::DdsOptions::fromConfig(section, file);
	if (!profile.empty()) o.profile_file = profile;
	if (o.profile_file.empty()) o.profile_file = dds::defaultProfilePath();
	if (domain >= 0) o.domain_id = domain;
	if (!robot_id.empty()) o.robot_id = robot_id;
	return o;
}

void addPlayCommand(CLI::App& app)
{
	auto a = std::make_shared<PlayArgs>();
	auto* cmd = app.add_subcommand(
	    "play",
	    "Publish a rawlog's IMU and wheel data over DDS as a ROS 2 robot would: sensor_msgs/Imu "
	    "on rt/imu/data and sensor_msgs/JointState (wheel angles from the encoder ticks) on "
	    "rt/joint_states, paced to the data's time.");
	cmd->add_option("--rawlog", a->rawlog, "Input rawlog")->required()->check(CLI::ExistingFile);
	cmd->add_option("--rate", a->rate,
	                "Pace: 1 = real time, 2 = twice as fast, 0 = as fast as possible")
	    ->capture_default_str()
	    ->check(CLI::NonNegativeNumber);
	cmd->add_option("--config", a->config,
	                "Pipeline YAML: the robot (encoder ticks per revolution) and `dds:`");
	cmd->add_option("--wait", a->wait, "Wait this long for a subscriber before starting [s]")
	    ->capture_default_str();
	cmd->add_option("--subscribers", a->subscribers,
	                "Wait for this many subscribers (e.g. several `live`) before starting")
	    ->capture_default_str()
	    ->check(CLI::PositiveNumber);
	cmd->add_option("--from", a->from, "Start this far into the data [s]")->capture_default_str();
	cmd->add_option("--sent-log", a->sent_log,
	                "CSV of each sample's stamp and monotonic send time [ns] (latency benchmark)");
	a->dds.addOptions(cmd);
	cmd->callback([a]() { throw ExitCode{runPlay(*a)}; });
}

void addLiveCommand(CLI::App& app)
{
	auto a = std::make_shared<LiveArgs>();
	auto* cmd = app.add_subcommand(
	    "live",
	    "Subscribe to sensor_msgs/Imu (rt/imu/data) and sensor_msgs/JointState (rt/joint_states), "
	    "run the same pipeline as replay (estimator, slide monitor, mapping), publish odometry, "
	    "pose and slide alerts, and write replay's outputs. Stops cleanly on SIGINT/SIGTERM.");
	cmd->add_option("--config", a->config,
	                "Pipeline YAML (robot, estimator, monitor, mapping, dds, the `pipeline:` and "
	                "`stages:` lists)");
	cmd->add_option("--out", a->out, "Output folder")->capture_default_str();
	cmd->add_option("--estimator", a->estimator, "Estimator class name, overriding the config");
	cmd->add_option("--scheme", a->scheme, "Measurement set of skidloc::SlipAwareEKF (1, 2, 3)")
	    ->check(CLI::Range(1, 3));
	cmd->add_option("--plugins", a->plugins,
	                "Comma-separated shared libraries to load first (they may register "
	                "estimators or observation classes)");
	cmd->add_flag("--no-map", a->no_map, "Do not build the OctoMap");
	cmd->add_option("--idle-exit", a->idle_exit,
	                "Stop this many seconds after the last sample (0: only on a signal) [s]");
	cmd->add_flag("--quiet", a->quiet, "No status lines on stderr");
	a->dds.addOptions(cmd);
	cmd->callback([a]() { throw ExitCode{runLive(*a)}; });
}

void addEchoCommand(CLI::App& app)
{
	auto a = std::make_shared<EchoArgs>();
	auto* cmd = app.add_subcommand(
	    "echo", "Print what arrives on skidloc's output topics, one JSON line per sample.");
	cmd->add_option("--topic", a->topic, "odom, pose, alerts or calibration")
	    ->check(CLI::IsMember({"odom", "pose", "alerts", "calibration"}));
	cmd->add_option("--count", a->count,
	                "Exit after this many samples (exit 3 if fewer arrive "
	                "before --timeout)");
	cmd->add_option("--timeout", a->timeout, "Exit after this long [s] (0: only on a signal)");
	cmd->add_option("--discover", a->discover,
	                "Instead: list the topics and types other participants announce within this "
	                "many seconds");
	cmd->add_option("--config", a->config, "Pipeline YAML (its `dds:` section)");
	a->dds.addOptions(cmd);
	cmd->callback([a]() { throw ExitCode{runEcho(*a)}; });
}

}  // namespace skidloc::app
