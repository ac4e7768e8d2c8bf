#pragma once
// Sensor models of the simulator: strapdown IMU, wheel encoders, rotating 3-D LiDAR, planar
// 2-D LiDAR, and the
// vision-like ground truth.

#include <Eigen/Core>
#include <random>

namespace skidloc::sim
{
/** A low-cost MEMS IMU. Defaults are typical datasheet values of such a part (e.g.
 *  accelerometer noise density 300 µg/√Hz, gyro 0.01 °/s/√Hz); see docs/simulator.md. */
struct ImuModel
{
	double rate = 125.0;                 ///< [Hz], the paper's IMU and EKF rate
	double accel_noise_density = 0.003;  ///< [m/s²/√Hz]
	double gyro_noise_density = 1.7e-4;  ///< [rad/s/√Hz]
	double accel_bias_sigma = 0.05;      ///< initial bias, per axis [m/s²]
	/** σ of the initial (turn-on) gyro bias of each axis x, y, z [rad/s]. */
	Eigen::Vector3d gyro_bias_sigma = Eigen::Vector3d::Constant(0.005);
	double accel_bias_walk = 1e-4;  ///< bias random walk [m/s³/√Hz]
	double gyro_bias_walk = 1e-5;   ///< bias random walk [rad/s²/√Hz]
};

struct WheelEncoderModel
{
	double rate = 50.0;    ///< CObservationOdometry readings per second [Hz]
	bool actions = false;  ///< also write CActionSkidSteerMovement actions
};

struct LidarModel
{
	bool enabled = true;
	double rate = 1.0;  ///< scans per second [Hz]
	int beams = 16;
	double vertical_min_deg = -15, vertical_max_deg = 15;  ///< beam elevations [deg]
	double horizontal_resolution_deg = 2.0;                ///< azimuth step [deg]
	double max_range = 30.0;                               ///< [m]
	double range_noise = 0.01;                             ///< σ [m]
	Eigen::Vector3d mount_xyz{0.0, 0.0, 0.40};             ///< sensor origin in B [m]
	double mount_yaw = 0.0;                                ///< [rad]
};

/** A planar 2-D LiDAR (CObservation2DRangeScan), like the scanners MRPT's icp-slam and
 *  pf-localization expect: one ring of beams at the mount height, counter-clockwise over the
 *  field of view centred ahead. Off unless a scenario enables it. */
struct Lidar2DModel
{
	bool enabled = false;
	double rate = 5.0;                           ///< scans per second [Hz]
	int beams = 360;                             ///< over the field of view
	double fov_deg = 360.0;                      ///< field of view [deg]
	double max_range = 20.0;                     ///< [m]
	double range_noise = 0.01;                   ///< σ [m]
	Eigen::Vector3d mount_xyz{0.10, 0.0, 0.30};  ///< sensor origin in B [m]
};

struct GroundTruthModel
{
	double rate = 30.0;          ///< [Hz]
	double resolution = 0.0149;  ///< position quantisation [m] (the paper's vision system)
};

struct SensorSuite
{
	ImuModel imu;
	WheelEncoderModel wheels;
	LidarModel lidar;
	Lidar2DModel lidar2d;
	GroundTruthModel ground_truth;
};

/** The IMU's time-varying biases and noise, from one random engine. */
class ImuErrors
{
public:
	ImuErrors(const ImuModel& m, std::mt19937_64& rng);
	/** Adds noise and bias to true specific force and rate, advancing the bias walks. */
	void corrupt(Eigen::Vector3d& accel, Eigen::Vector3d& gyro);

private:
	ImuModel m_;
	std::mt19937_64& rng_;
	std::normal_distribution<double> n_{0.0, 1.0};
	Eigen::Vector3d b_acc_, b_gyr_;
};

}  // namespace skidloc::sim
