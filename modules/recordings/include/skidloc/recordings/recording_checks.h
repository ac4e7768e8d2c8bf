#pragma once
// What a recording must satisfy before it becomes a rawlog, and the rates it has: an IMU in
// the units and axes skidloc expects (specific force of about +g on z at rest), wheels and a
// reference on the IMU's time base.

#include <skidloc/recordings/recording.h>

#include <nlohmann/json.hpp>

namespace skidloc::recordings
{
struct StreamTiming
{
	std::size_t samples = 0;
	double start = 0, end = 0;   ///< [s]
	double median_interval = 0;  ///< between consecutive samples [s]
	double p90_interval = 0;
	double rate() const { return median_interval > 0 ? 1.0 / median_interval : 0.0; }  ///< [Hz]
};

struct RecordingReport
{
	StreamTiming imu, wheels, reference;
	double rest_accel = 0;         ///< median |A_B| at rest [m/s²]
	double rest_accel_z = 0;       ///< median A_Bz at rest [m/s²]
	std::size_t rest_samples = 0;  ///< IMU samples found at rest (0: every sample was used)
	nlohmann::ordered_json toJson(const Recording& r) const;
};

/** Throws io::InputError with one line naming the source and what is wrong: a stream
 *  empty, an accelerometer whose |A_B| at rest is far from g (in g, gravity removed, or
 *  unknown units) or whose z axis points down, gyro rates no robot turns at (deg/s read as
 *  rad/s), wheels or a reference whose times do not overlap the IMU's. */
RecordingReport checkRecording(const Recording& r);

StreamTiming timingOf(const std::vector<double>& t);

}  // namespace skidloc::recordings
