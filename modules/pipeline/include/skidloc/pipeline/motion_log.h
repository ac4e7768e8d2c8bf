#pragma once
// A rawlog's IMU and wheel samples as the estimator sees them (every object through the
// ObservationAdapter), in file order: for checks of the data against a reference or against
// itself (`skidloc geometry`, the importer's tests) that need no filter run.

#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>

#include <string>
#include <vector>

namespace skidloc::pipeline
{
struct MotionLog
{
	std::vector<estimation::ImuSample> imu;
	std::vector<estimation::WheelSpeedSample> wheels;
	std::size_t point_clouds = 0;  ///< CObservationPointCloud objects seen
};

/** Reads the whole rawlog; throws io::InputError naming the file on a bad one. */
MotionLog readMotionLog(const std::string& rawlog, const io::RobotConfig& robot);

}  // namespace skidloc::pipeline
