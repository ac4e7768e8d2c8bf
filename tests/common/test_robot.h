#pragma once
// A robot description for unit tests (no file needed), and random SPD matrices.

#include <skidloc/io/robot_config.h>

#include <Eigen/Core>
#include <random>

namespace skidloc::test
{
/** The P3-AT-like robot of config/robot.yaml, with an IMU lever arm to exercise it. */
inline io::RobotConfig testRobot()
{
	io::RobotConfig r;
	r.wheel_radius = 0.1075;
	r.track_width = 0.4;
	r.wheelbase = 0.27;
	r.mass = 12;
	r.yaw_inertia = 0.5;
	r.encoder_ticks_per_rev = 19150;
	r.imu_position = {0.05, 0.02, 0.2};
	return r;
}

/** A random symmetric positive definite N×N matrix, A Aᵀ · scale + floor · I. */
template <int N>
Eigen::Matrix<double, N, N> randomSpd(unsigned seed, double scale = 1.0, double floor = 0.0)
{
	std::mt19937 rng(seed);
	std::normal_distribution<double> n;
	Eigen::Matrix<double, N, N> A;
	for (int i = 0; i < N * N; ++i) A.data()[i] = n(rng);
	return A * A.transpose() * scale + Eigen::Matrix<double, N, N>::Identity() * floor;
}
}  // namespace skidloc::test
