#pragma once
// What a drive's data imply of the robot's effective geometry, without any filter: the
// effective track width W_e (k r (ω_R − ω_L) = W_e ψ̇, docs/equations.md "The effective track
// width") from the gyro against the wheels, and with a reference trajectory W_e and the
// effective wheel radius from the reference. The yardstick `skidloc calibrate` and the online
// calibration are checked against on real drives (scripts/real_data_eval.sh).
//
// Over windows of `window` seconds: D = ∫ r (ω_R − ω_L) dt and Y = the yaw change (∫ ω_z dt,
// or the reference's), W_e = Σ D Y / Σ Y² over the windows that turn (|Y| ≥ min_turn); the
// radius r_e = Σ s A / Σ A² over the straight ones (the reference's forward displacement s
// against A = ∫ (ω_L + ω_R)/2 dt). Windows with a reference gap or jump are left out. The
// reference is put on the IMU's clock first (its latency taken out, as label-slides does).

#include <skidloc/estimation/samples.h>
#include <skidloc/eval/time_offset.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/tum_writer.h>

#include <limits>
#include <vector>

namespace skidloc::eval
{
struct GeometryEstimate
{
	double value = std::numeric_limits<double>::quiet_NaN();  ///< [m]
	double p10 = value, p90 = value;                          ///< of the single windows' ratios [m]
	std::size_t windows = 0;
};

struct EffectiveGeometry
{
	GeometryEstimate track_width_gyro;        ///< W_e from the gyro
	GeometryEstimate track_width_reference;   ///< W_e from the reference's yaw
	GeometryEstimate wheel_radius_reference;  ///< r_e from the reference's displacement
	std::size_t skipped_windows = 0;          ///< reference gaps and jumps
	/** Added to the reference's stamps first: the shift that best aligns its yaw rate with the
	 *  gyro's within ±max_time_offset (a reference's latency; 0 when not estimated). */
	TimeOffset reference_clock;
};

struct GeometryOptions
{
	double window = 1.0;           ///< [s]
	double min_turn = 0.2;         ///< |yaw change| of a turning window [rad]
	double max_straight = 0.05;    ///< |yaw change| of a straight window [rad]
	double min_roll = 0.5;         ///< |A| of a moving straight window [rad of wheel]
	double max_gap = 0.5;          ///< a reference sample within this of each end [s]
	double max_speed = 5.0;        ///< faster is a reference jump [m/s]
	double max_time_offset = 1.0;  ///< the reference's latency looked for, at most [s]
};

EffectiveGeometry effectiveGeometry(const std::vector<estimation::ImuSample>& imu,
                                    const std::vector<estimation::WheelSpeedSample>& wheels,
                                    const std::vector<io::StampedPose>& reference,
                                    const io::RobotConfig& robot, const GeometryOptions& o = {});

}  // namespace skidloc::eval
