#pragma once
// The robot description of config/robot.yaml, loaded and validated.

#include <skidloc/dynamics/robot_dynamics.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/kinematics/skid_steer_motion.h>

#include <Eigen/Core>
#include <string>

namespace skidloc::io
{
/** The track multiplier W_e/W: what robot.yaml's effective_track_width may be, and the band
 *  outside which data that implies it (DataChecks, `calibrate`) is warned about: a
 *  skid-steered robot gives 1 to about 2.5. */
inline constexpr double kTrackMultiplierMin = 0.5, kTrackMultiplierMax = 5.0;
inline constexpr double kPlausibleTrackMultiplierMin = 0.8, kPlausibleTrackMultiplierMax = 4.0;

struct RobotConfig
{
	double wheel_radius = 0;  ///< r [m]
	double track_width = 0;   ///< W [m], lateral distance between wheel centre lines
	double wheelbase = 0;     ///< L [m], longitudinal distance between axles
	Eigen::Vector3d imu_position = Eigen::Vector3d::Zero();  ///< (x_M, y_M, z_M) in B [m]
	double mass = 0;                                         ///< m [kg]
	double yaw_inertia = 0;                                  ///< I_G [kg·m²]
	long encoder_ticks_per_rev = 0;                          ///< encoder ticks per wheel revolution
	kinematics::SModel s_model;     ///< a1 [m], a2, a3 of eq. (10); default: the paper's
	bool s_model_fitted = false;    ///< robot.yaml gives s_model (else the paper's law applies)
	double mass_centre_x = 0;       ///< x of the mass centre in B [m] (optional, default 0)
	double max_wheel_speed = 15.0;  ///< motor limit |ω| [rad/s] (optional)
	/** W_e [m]: the width for which r (ω_R − ω_L)/W_e is the yaw rate (optional, from
	 *  `skidloc calibrate`; 0: not given). Wheel odometry's; the EKF's yaw is the gyro's. */
	double effective_track_width = 0;

	/** The track width of wheel odometry's yaw rate: effective_track_width, or W. */
	double yawTrackWidth() const
	{
		return effective_track_width > 0 ? effective_track_width : track_width;
	}

	kinematics::SkidSteerGeometry geometry() const { return {wheel_radius, track_width, s_model}; }
	/** The parameters of the planar dynamics (modules/dynamics) for this robot. */
	dynamics::RobotDynamicsParams dynamicsParams() const;

	/** Reads and validates a map holding the keys of config/robot.yaml. */
	static RobotConfig fromYaml(YamlSection& section);
	/** Loads a robot YAML file (the whole file is the robot map). */
	static RobotConfig load(const std::string& file);
	/** The robot as a YAML file that load() reads back, every key with its unit in a
	 *  comment, after `header` (comment lines, each starting with '#'). */
	std::string toYaml(const std::string& header = "") const;
};

}  // namespace skidloc::io
