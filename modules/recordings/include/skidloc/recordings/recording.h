#pragma once
// What a robot recorded, read from CSV files or a ROS bag and converted to skidloc's frames and
// units (body frame x forward, y left, z up; rad/s, m/s², s since the epoch), before it is
// written as an MRPT rawlog (rawlog_export.h). Each stream is in time order.

#include <skidloc/io/tum_writer.h>

#include <mrpt/obs/CObservationPointCloud.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace skidloc::recordings
{
struct ImuRecord
{
	double t = 0;                                     ///< [s]
	Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< ω_B [rad/s]
	Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< specific force A_B [m/s²]
};

/** What a wheel record holds for each side. */
enum class WheelQuantity
{
	speed,  ///< angular speed [rad/s], positive forward
	angle,  ///< accumulated angle [rad] (a joint position)
	ticks   ///< accumulated encoder ticks
};

struct WheelRecord
{
	double t = 0;  ///< [s]
	double left = 0, right = 0;
};

/** A stream's counts: read, kept, and what was dropped, by reason. */
struct StreamStats
{
	std::string source;  ///< the file or topic it came from
	std::size_t read = 0;
	std::map<std::string, std::size_t> dropped;  ///< e.g. "repeats" (sample-and-hold)
	std::size_t reordered = 0;                   ///< records that came out of time order
	bool sample_and_hold = false;                ///< detected (recording_checks.h)
};

struct Recording
{
	std::vector<ImuRecord> imu;
	WheelQuantity wheel_quantity = WheelQuantity::speed;
	std::vector<WheelRecord> wheels;
	long ticks_per_rev = 0;                  ///< for WheelQuantity::ticks
	std::vector<io::StampedPose> reference;  ///< body poses (a reference trajectory)
	std::vector<mrpt::obs::CObservationPointCloud::Ptr> clouds;  ///< with their sensor poses
	StreamStats imu_stats, wheel_stats, reference_stats, cloud_stats;
	std::vector<std::string> warnings;
};

}  // namespace skidloc::recordings
