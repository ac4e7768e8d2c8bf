#pragma once
// Slides labelled from a reference trajectory (issue 33), so that slide alerts can be scored
// on any data with a reference, real or simulated (docs/howto-slide-alerts.md, "Labels from a
// reference"). The robot slides where the body's lateral velocity at G, from the reference,
// leaves what its calibrated kinematics allow, v_Gy = −Ŝ(γ) ψ̇ (eq. 3, 8–10), by more than a
// margin, for longer than a minimum duration:
//
//   - the reference is smoothed by a local linear fit of x, y and yaw over ±`smoothing` of its
//     own samples' times (its jitter and 10 Hz rate are averaged out, its latency is not
//     needed: the model compares the reference with itself and the wheels);
//   - Ŝ(γ) is (10) fitted to the reference's own turning, the slides left out (robust, three
//     passes), or robot.yaml's (`fit_kinematics: false`);
//   - ψ̇ is the fit's yaw rate, γ comes from the wheel speeds (eq. 9 with no slip);
//   - the margin is `margin` or `noise_factor` times the reference's own noise, whichever is
//     larger: the median σ of the fitted velocity from the positions' scatter about each local
//     fit (stamp jitter, ICP or vision noise; a slide is no scatter);
//   - gaps longer than `max_gap` and jumps further than `max_jump` faster than `max_speed`
//     (ICP relocalisation: 0.3–1 m in 0.2 s) are skipped, counted and widened by `smoothing` on
//     both sides, never labelled slides.
// The reference's stamps are first moved to the rawlog's clock: by the offset that best aligns
// its yaw rate with the gyro's (a lidar-ICP reference's latency, 0.28–0.38 s on the Warthog),
// so that the labels are on the clock of the alerts they score. A reference on another time
// base than the wheels (no overlap, or an offset beyond `max_time_offset`), or in another frame
// (its yaw rate does not follow the gyro's, its heading is not the direction of travel), is an
// error.

#include <skidloc/estimation/samples.h>
#include <skidloc/eval/slide_scoring.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/tum_writer.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace skidloc::eval
{
struct SlideLabelOptions
{
	double smoothing = 0.3;     ///< half-width of the local fit [s]
	double margin = 0.05;       ///< lateral speed beyond the model that is a slide [m/s]
	double noise_factor = 4.0;  ///< the margin is at least this many σ of the reference's noise
	double min_duration = 0.3;  ///< [s]
	double merge_gap = 0.5;     ///< slides closer than this are one [s]
	double min_speed = 0.1;     ///< the robot moves: |v_Gx| above this [m/s]
	double max_gap = 0.5;       ///< a longer reference gap is skipped [s]
	double max_speed = 5.0;     ///< faster between two reference samples is a jump [m/s] ...
	double max_jump = 0.25;     ///< ... if it also moves further than this [m]
	double step = 0.05;         ///< the labels' time step [s]
	/** Compare with (10) fitted to the reference's own turns, slides left out (true), or with
	 *  robot.yaml's s_model (false): a calibrated Ŝ(γ) learned through the filter carries its
	 *  errors (the Warthog's: 0.25–0.31 m where its reference says 0.02–0.16 m). */
	bool fit_kinematics = true;
	/** Added to the reference's stamps to put them on the rawlog's clock [s]; NaN: estimated
	 *  from the yaw rates (time_offset.h), which corrects a reference's latency. */
	double time_offset = std::numeric_limits<double>::quiet_NaN();
	/** An estimated offset beyond this is another time base: an error [s]. */
	double max_time_offset = 1.0;
};

/** The lateral kinematics a label compares with: Ŝ(γ) of (10), or a constant S. */
struct Kinematics
{
	kinematics::SModel s_model;
	double constant_s = std::numeric_limits<double>::quiet_NaN();  ///< [m], when finite
	std::string source;
	double operator()(double gamma) const
	{
		return std::isfinite(constant_s) ? constant_s : s_model(gamma);
	}
};

struct SlideLabels
{
	std::vector<Interval> slides;
	std::vector<Interval> skipped;  ///< cause "gap" or "jump"
	std::size_t gaps = 0, jumps = 0;
	double labelled_time = 0;  ///< span the labels cover, skipped stretches excluded [s]
	double sliding_time = 0, skipped_time = 0;
	double noise_std = 0;       ///< median σ of the reference's fitted velocity [m/s]
	double margin_used = 0;     ///< the margin in effect [m/s]
	double yaw_rate_slope = 0;  ///< reference yaw rate against the gyro's (1: the same frame)
	double time_offset = 0;     ///< added to the reference's stamps [s]
	double time_offset_correlation = std::numeric_limits<double>::quiet_NaN();  ///< at it
	/** "estimated", "given", or "none" (too little turning, no gyro, or no clear peak:
	 *  time_offset.h) */
	std::string time_offset_source;
	Kinematics model;  ///< what the lateral velocity was compared with
	nlohmann::ordered_json toJson(const SlideLabelOptions& o) const;
};

/** Labels the slides; throws io::InputError (time base, frame) naming `reference_name`. */
SlideLabels labelSlides(const std::vector<io::StampedPose>& reference,
                        const std::vector<estimation::ImuSample>& imu,
                        const std::vector<estimation::WheelSpeedSample>& wheels,
                        const io::RobotConfig& robot, const SlideLabelOptions& o,
                        const std::string& reference_name);

}  // namespace skidloc::eval
