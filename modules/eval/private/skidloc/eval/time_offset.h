#pragma once
// The offset between a reference trajectory's clock and the rawlog's, from the yaw rate both
// measure: a lidar-ICP or GNSS reference is stamped when its solution is ready, often a few
// tenths of a second after the motion (the Warthog's: 0.28–0.38 s), and a reference from
// another clock can be off by seconds.

#include <skidloc/estimation/samples.h>

#include <cmath>
#include <vector>

namespace skidloc::eval
{
struct TimeOffset
{
	/** Add this to the reference's stamps to bring them to the rawlog's clock [s]. */
	double offset = 0;
	/** The correlation of the two yaw rates at that offset; NaN when not estimated. */
	double correlation = NAN;
	bool estimated = false;  ///< false: too little turning (or no gyro) to tell
};

/** The L in [−search, search] that maximises the correlation between the reference's yaw rate
 *  wz_ref[k] at times t[k] and the gyro's z rate at t[k] + L (interpolated on a 0.01 s grid,
 *  the peak refined by a parabola). Estimated only with at least 100 pairs, a yaw-rate spread
 *  of 0.05 rad/s or more and a peak correlation of 0.5 or more. */
TimeOffset estimateTimeOffset(const std::vector<double>& t, const std::vector<double>& wz_ref,
                              const std::vector<estimation::ImuSample>& imu, double search);
}  // namespace skidloc::eval
