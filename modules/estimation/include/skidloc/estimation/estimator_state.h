#pragma once
// What every estimator reports at each step.

#include <Eigen/Core>

#include <cstddef>
#include <limits>

namespace skidloc::estimation
{
struct EstimatorState
{
	static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

	double t = 0;                                             ///< [s]
	Eigen::Vector3d position = Eigen::Vector3d::Zero();       ///< of G in the world frame [m]
	Eigen::Vector3d euler = Eigen::Vector3d::Zero();          ///< roll, pitch, yaw [rad]
	Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero();  ///< of G in B [m/s]
	double yaw_rate = 0;                                      ///< ψ̇ [rad/s]
	/** Covariance of (x, y, z, roll, pitch, yaw). */
	Eigen::Matrix<double, 6, 6> pose_cov = Eigen::Matrix<double, 6, 6>::Zero();
	double slip_l = kNaN, slip_r = kNaN;  ///< λ_L, λ_R, eq. (2)
	double gamma = kNaN;                  ///< eq. (9)
	double s_hat = kNaN;                  ///< Ŝ(γ), eq. (10) [m]
	double s_measured = kNaN;             ///< −v_Gy/ψ̇, eq. (3) [m]; NaN at small yaw rates
	/** Innovations of the v_Bx, v_By, v_Bz pseudo-measurements at this step [m/s]; NaN for
	 *  those not applied. */
	Eigen::Vector3d innovation = Eigen::Vector3d::Constant(kNaN);
	/** Their predicted σ [m/s] (the filter's uncertainty, the model's error and its white part):
	 *  innovation / innovation_std is in units of the filter's own uncertainty, what the slide
	 *  monitor's CUSUM watches. NaN where not applied or not known. */
	Eigen::Vector3d innovation_std = Eigen::Vector3d::Constant(kNaN);
	/** For the velocity-error analysis of §III-C, eq. (20)–(24): G = (C_B0^I)ᵀ W2, the
	 *  body-frame velocity block of this step's Kalman gain (columns: v_Bx, v_By, v_Bz
	 *  pseudo-measurements; zero for those not applied), the horizontal specific force
	 *  (a_Bx, a_By) [m/s²] and the prediction interval [s]. */
	Eigen::Matrix3d velocity_gain = Eigen::Matrix3d::Constant(kNaN);
	Eigen::Vector2d accel_horizontal = Eigen::Vector2d::Constant(kNaN);
	double dt = kNaN;
	/** The IMU's estimated biases (accelerometer [m/s²], gyro [rad/s]); NaN when the
	 *  estimator has no bias states. */
	Eigen::Vector3d accel_bias = Eigen::Vector3d::Constant(kNaN);
	Eigen::Vector3d gyro_bias = Eigen::Vector3d::Constant(kNaN);
	/** Robot parameters learned online, with their standard deviations; NaN when not
	 *  estimated: Ŝ(0) and Ŝ(±1) of eq. (10) [m], and the wheel-radius scale [-] (the
	 *  effective radius over robot.yaml's). */
	struct Calibration
	{
		double s0 = kNaN, s1 = kNaN, wheel_scale = kNaN;
		double s0_std = kNaN, s1_std = kNaN, wheel_scale_std = kNaN;
		/** The effective track width W_e [m]: k r (ω_R − ω_L) = W_e ψ̇ (TrackWidthEstimate). */
		double effective_track_width = kNaN, effective_track_width_std = kNaN;
		/** The IMU's mounting pitch relative to B [rad] (v_Mz = β v_Mx), when learned. */
		double imu_pitch = kNaN, imu_pitch_std = kNaN;
		/** The filter steps each has learned from so far: Ŝ's anchors, the wheel scale,
		 *  W_e's turning samples (0 when not estimated). */
		std::size_t s_samples = 0, wheel_scale_samples = 0, track_width_samples = 0;
	} calibration;
};

}  // namespace skidloc::estimation
