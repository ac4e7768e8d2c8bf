#pragma once
// The planar pose error e = truth − estimate of (x, y, yaw) per sample, with the covariance
// the estimator published for it: the input of the consistency test (consistency.h) and of
// the yaw errors of `eval --runs`.

#include <skidloc/io/csv_table.h>
#include <skidloc/io/tum_writer.h>

#include <Eigen/Core>
#include <vector>

namespace skidloc::eval
{
struct PoseError
{
	double t = 0;       ///< [s]
	Eigen::Vector3d e;  ///< truth − estimate: x [m], y [m], yaw [rad] wrapped to ±π
	Eigen::Matrix3d P;  ///< covariance of (x, y, yaw) of the estimate; NaN if unknown
};

/** True when states.csv has the six columns of the (x, y, yaw) covariance: var_x, var_y,
 *  var_yaw, cov_xy, cov_x_yaw, cov_y_yaw. */
bool hasPoseCovariance(const io::CsvTable& states);

/** Rows of states.csv matched to X.truth.csv by time (within 1 ms). The truth is expressed in
 *  the frame of its first row: the estimate's world frame starts at the first pose (a no-op
 *  for `skidloc sim`, whose runs start at the origin heading along x). P comes from the
 *  covariance columns when all six exist, else NaN. Throws io::InputError for missing t, x,
 *  y, yaw columns. */
std::vector<PoseError> poseErrors(const io::CsvTable& states, const io::CsvTable& truth);

/** The same from TUM trajectories: the estimate interpolated at the ground-truth times (as
 *  compareTrajectories does), the ground truth used as it is; P is NaN. */
std::vector<PoseError> poseErrors(const std::vector<io::StampedPose>& gt,
                                  const std::vector<io::StampedPose>& est);

/** Heading of an orientation about the world z axis [rad]. */
double yawOf(const Eigen::Quaterniond& q);
}  // namespace skidloc::eval
