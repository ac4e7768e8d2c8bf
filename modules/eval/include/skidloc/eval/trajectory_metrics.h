#pragma once
// Trajectory accuracy against ground truth: ATE (with optional rigid alignment), RPE over a
// travelled distance, and final drift — the usual definitions (Sturm et al., TUM RGB-D
// benchmark; as in evo).

#include <skidloc/io/tum_writer.h>

#include <optional>
#include <string>
#include <vector>

namespace skidloc::eval
{
enum class Alignment
{
	None,  ///< runs start at a known pose: the default
	SE2,   ///< best rigid motion in the plane (x, y, yaw)
	SE3    ///< best rigid motion in 3-D (Umeyama, no scale)
};
Alignment parseAlignment(const std::string& s);

struct ErrorStats
{
	double rmse = 0, mean = 0, median = 0, max = 0;
	std::size_t n = 0;
	static ErrorStats of(std::vector<double> errors);
};

struct TrajectoryMetrics
{
	ErrorStats ate;             ///< position error [m] at the matched times
	ErrorStats rpe;             ///< translation error [m] of relative motions over rpe_distance
	double rpe_distance = 1.0;  ///< [m]
	double path_length = 0;     ///< of the ground truth [m]
	double final_error = 0;     ///< position error at the last common time [m]
	double final_drift_percent = 0;  ///< final_error / path_length · 100
	double duration = 0;             ///< of the compared span [s]
};

/** The estimate interpolated at time t (linear in position, slerp in orientation); empty
 *  outside its time span. `est` must be sorted by time. */
std::optional<io::StampedPose> interpolate(const std::vector<io::StampedPose>& est, double t);

/** Compares `est` with `gt` at the ground-truth times inside the estimate's time span, or,
 *  when the estimate has fewer than half as many poses (icp-slam's path: one per scan), at
 *  the estimate's times inside the ground truth's. Throws std::invalid_argument when they share
 * fewer than 2 times. */
/** `planar`: errors in x and y only (a reference whose height means nothing for a ground
 *  robot's planar estimate: GNSS altitude, ICP on rolling terrain); else 3-D. */
TrajectoryMetrics compareTrajectories(const std::vector<io::StampedPose>& gt,
                                      const std::vector<io::StampedPose>& est,
                                      Alignment align = Alignment::None, double rpe_distance = 1.0,
                                      bool planar = false);

}  // namespace skidloc::eval
