#pragma once
// A rotating multi-beam LiDAR by ray casting into the World. Each scan is taken at one
// instant (no motion distortion) and returned in the sensor frame with its mounting pose.

#include <skidloc/dynamics/robot_dynamics.h>
#include <skidloc/sim/sensor_models.h>
#include <skidloc/sim/world.h>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>

#include <random>
#include <vector>

namespace skidloc::sim
{
class LidarSimulator
{
public:
	LidarSimulator(const LidarModel& m, const World& w, unsigned long seed);
	/** One scan from the robot at `s`, stamped `epoch_time` [s]. */
	mrpt::obs::CObservationPointCloud::Ptr scan(double epoch_time, const dynamics::PlanarState& s);
	/** Unit beam directions in the sensor frame, in firing order. */
	const std::vector<Eigen::Vector3d>& directions() const { return dirs_; }

private:
	LidarModel m_;
	const World& world_;
	std::mt19937_64 rng_;
	std::normal_distribution<double> noise_;
	std::vector<Eigen::Vector3d> dirs_;
};
/** A planar scanner by ray casting into the World, at one instant per scan. */
class Lidar2DSimulator
{
public:
	Lidar2DSimulator(const Lidar2DModel& m, const World& w, unsigned long seed);
	/** One scan from the robot at `s`, stamped `epoch_time` [s]; label `lidar2d`. */
	mrpt::obs::CObservation2DRangeScan::Ptr scan(double epoch_time, const dynamics::PlanarState& s);

private:
	Lidar2DModel m_;
	const World& world_;
	std::mt19937_64 rng_;
	std::normal_distribution<double> noise_;
};
}  // namespace skidloc::sim
