#pragma once
// The offset between a reference trajectory's clock and the rawlog's, from the yaw rate both
// measure: a lidar-ICP or GNSS reference is stamped when its solution is ready, often a few
// tenths of a second after the motion (the Warthog's: 0.28–0.38 s), and a reference from
// another clock can be off by seconds. `label-slides` and `geometry` both put the reference on
// the rawlog's clock with estimateReferenceClock() before they use it.

#include <skidloc/estimation/samples.h>
#include <skidloc/io/tum_writer.h>

#include <limits>
#include <string>
#include <vector>

namespace skidloc::eval
{
struct TimeOffset
{
	static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
	/** Add this to the reference's stamps to bring them to the rawlog's clock [s]; 0 when not
	 *  estimated. */
	double offset = 0;
	double correlation = kNaN;  ///< of the two yaw rates at that offset; NaN: not estimated
	bool estimated = false;     ///< false: too little turning, no gyro, or no clear peak
	/** The best alignment beyond ±max_offset (within the search), if any: a reference on
	 *  another time base when it is clearly better than the one within. */
	double beyond_offset = kNaN, beyond_correlation = kNaN;
	bool given = false;  ///< set by the caller, not estimated
	/** "estimated", "given" or "none" (what X.slides.json and `geometry --json` write). */
	std::string source() const { return given ? "given" : estimated ? "estimated" : "none"; }
};

/** The L that maximises the correlation between the reference's yaw rate wz_ref[k] at times
 *  t[k] and the gyro's z rate at t[k] + L (interpolated on a 0.01 s grid, the peak refined by a
 *  parabola), over |L| ≤ max_offset, and the best beyond it up to |L| ≤ search. A lag counts
 *  only where it pairs at least 80 % of the samples the best-paired lag does. Claimed
 *  (`estimated`) with at least 100 pairs, a yaw-rate spread of 0.05 rad/s or more, a peak
 *  correlation of 0.5 or more, and no stronger anti-correlation (a reference whose yaw rate is
 *  minus the gyro's, z down, is a frame error, not an offset). Throws std::invalid_argument
 *  when t and wz_ref differ in length. */
TimeOffset estimateTimeOffset(const std::vector<double>& t, const std::vector<double>& wz_ref,
                              const std::vector<estimation::ImuSample>& imu, double max_offset,
                              double search);

/** The reference's yaw rate every 0.05 s over the span it shares with the IMU, by a local
 *  linear fit of its yaw over ±0.3 s (windows with fewer than 4 samples, not spanning both
 *  sides, or across a gap longer than max_gap are left out), against the gyro's:
 *  estimateTimeOffset() of the two. */
TimeOffset estimateReferenceClock(const std::vector<io::StampedPose>& reference,
                                  const std::vector<estimation::ImuSample>& imu, double max_offset,
                                  double search, double max_gap);

/** The shift that puts `reference` on the rawlog's clock: `given` when finite (source
 *  "given"), else estimateReferenceClock() within ±max_offset, looked for over ±max(10 s,
 *  2 max_offset). An alignment beyond max_offset clearly better than the one within (by 0.1
 *  in correlation) is another time base: io::InputError naming `name`. */
TimeOffset referenceClock(const std::vector<io::StampedPose>& reference,
                          const std::vector<estimation::ImuSample>& imu, double given,
                          double max_offset, double max_gap, const std::string& name);
}  // namespace skidloc::eval
