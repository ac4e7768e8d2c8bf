#pragma once
// The sensor samples an estimator consumes, independent of where they came from (a rawlog,
// DDS, a simulator). Times are seconds since the epoch.

#include <Eigen/Core>

namespace skidloc::estimation
{
/** One strapdown IMU reading in the IMU/body frame. */
struct ImuSample
{
	double t = 0;                                          ///< [s]
	Eigen::Vector3d accel_body = Eigen::Vector3d::Zero();  ///< specific force A_B [m/s²]
	Eigen::Vector3d gyro_body = Eigen::Vector3d::Zero();   ///< ω_B [rad/s]
};

/** Mean wheel angular speeds of both sides over (t − dt, t]. */
struct WheelSpeedSample
{
	double t = 0;                     ///< end of the interval [s]
	double dt = 0;                    ///< interval [s], > 0
	double omega_l = 0, omega_r = 0;  ///< [rad/s], positive forward
};

/** A pose increment of G over (t − dt, t] measured by some odometry (e.g. MRPT's
 *  CActionRobotMovement2D), in the body frame at the interval start. */
struct OdometryIncrementSample
{
	double t = 0;                                     ///< [s]
	double dt = 0;                                    ///< [s], >= 0 (0 when unknown)
	Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< dx [m], dy [m], dyaw [rad]
	Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

}  // namespace skidloc::estimation
