// `skidloc sim`: arguments → Scenario → runSimulation() → files.

#include "sim_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/sim/simulator.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
struct SimArgs
{
	RobotChoice robot;
	std::string scenario, out;
	unsigned long seed = 1;
	bool quiet = false;
};

int runSim(const SimArgs& a)
{
	const auto robot = a.robot.load();
	auto sc = sim::Scenario::load(sim::Scenario::resolve(a.scenario), robot);
	sc.prepare(a.seed);
	const auto outputs = sim::SimOutputs::beside(a.out);
	const auto folder = std::filesystem::path(a.out).parent_path();
	std::error_code ec;
	if (!folder.empty()) std::filesystem::create_directories(folder, ec);
	const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
	const auto progress = [&](double t)
	{
		// Ctrl-C: nothing under a final name (the outputs are renamed at the end only).
		if (stopRequested().load())
		{
			std::cerr << (tty ? "\n" : "") << "[sim] interrupted at " << t
			          << " s of simulated time: nothing written\n";
			throw ExitCode{130};
		}
		if (tty)
			std::fprintf(stderr, "\r[sim] %s: %.0f / %.0f s   ", sc.name.c_str(), t, sc.duration);
	};
	const auto st = sim::runSimulation(sc, robot, a.seed, outputs, progress);
	if (tty) std::fprintf(stderr, "\n");
	if (!a.quiet)
		std::cerr << "[sim] " << sc.name << " (seed " << a.seed << "): " << st.imu << " IMU, "
		          << st.odometry << " wheel, " << st.scans << " LiDAR"
		          << (st.scans_2d ? ", " + std::to_string(st.scans_2d) + " 2-D LiDAR"
		                          : std::string())
		          << " observations; " << st.slides << " true slides (" << st.sliding_time
		          << " s); wrote " << outputs.rawlog << ", " << outputs.gt_tum << ", "
		          << outputs.truth_csv << ", " << outputs.slides_json << "\n";
	return 0;
}
}  // namespace

void addSimCommand(CLI::App& app)
{
	auto a = std::make_shared<SimArgs>();
	auto* cmd = app.add_subcommand(
	    "sim",
	    "Simulate a scenario with the skid-steer dynamics and write it as an MRPT rawlog "
	    "(IMU, wheel encoders, 3-D LiDAR) with ground truth:\nX.rawlog, X.gt.tum (poses of "
	    "G), X.truth.csv (true slips, S, gamma, terrain per IMU sample), X.slides.json (true "
	    "sliding intervals). Deterministic: the same seed gives the same bytes.");
	cmd->add_option("--scenario", a->scenario,
	                "Scenario name (config/scenarios/NAME.yaml) or a YAML file")
	    ->required();
	cmd->add_option("--out", a->out, "Output rawlog path X.rawlog (the other files go beside it)")
	    ->required();
	cmd->add_option("--seed", a->seed, "Random seed of the sensor noise and random drives")
	    ->capture_default_str();
	a->robot.addOptions(cmd);
	cmd->add_flag("--quiet", a->quiet, "No progress or summary on stderr");
	cmd->callback([a]() { throw ExitCode{runSim(*a)}; });
}

}  // namespace skidloc::app
