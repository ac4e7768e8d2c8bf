#pragma once
// Runs a scenario: robot dynamics at a fixed rate, sensors sampled from the true motion, and
// everything written as an MRPT rawlog plus ground-truth files.

#include <skidloc/io/robot_config.h>
#include <skidloc/sim/scenario.h>

#include <atomic>
#include <functional>
#include <string>

namespace skidloc::sim
{
struct SimOutputs
{
	std::string rawlog, gt_tum, truth_csv, slides_json;
	/** X.rawlog → X.gt.tum, X.truth.csv, X.slides.json beside it. */
	static SimOutputs beside(const std::string& rawlog_path);
};

struct SimStats
{
	std::size_t imu = 0, odometry = 0, scans = 0, scans_2d = 0, actions = 0, gt_poses = 0,
	            slides = 0;
	double sliding_time = 0;  ///< [s]
};

/** Epoch time of the scenario's t = 0 [s] (fixed, so output bytes depend on the seed only). */
constexpr double kSimEpoch = 1700000000.0;

/** Simulates the scenario and writes all outputs atomically (nothing appears under the output
 *  names unless the whole run succeeds). `progress` gets the simulated time. */
SimStats runSimulation(const Scenario& scenario, const io::RobotConfig& robot, unsigned long seed,
                       const SimOutputs& out, const std::function<void(double)>& progress = {});

}  // namespace skidloc::sim
