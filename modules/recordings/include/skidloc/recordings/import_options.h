#pragma once
// How a recording is laid out: CSV column names, units, frames, ROS topics and wheel joints,
// and what to do with a logger's repeated messages. Defaults are the CSV layout of
// ../shared/realdata/README.md (imu.csv `t,gx,gy,gz,ax,ay,az`, wheels.csv `t,w_left,w_right`)
// and the usual ROS topic names; `skidloc import --format F.yaml` (loadFrom) or its flags
// change them. config/import/format.yaml documents every key with its unit.

#include <skidloc/io/yaml_section.h>

#include <array>
#include <string>
#include <vector>

namespace skidloc::recordings
{
/** Axes of a body frame: x forward, y left, z up (ROS REP 103), or x forward, y right, z down
 *  (aerospace, many IMU datasheets); FRD data are turned to FLU (y and z negated). */
enum class Frame
{
	flu,
	frd
};

enum class WheelUnit
{
	rad_per_s,
	deg_per_s,
	rpm,
	rim_m_per_s,  ///< rim speed r ω [m/s]: divided by the wheel radius
	rad,          ///< accumulated angle
	deg,
	ticks  ///< accumulated encoder counts (needs ticks_per_rev)
};

struct ImportOptions
{
	// CSV layout
	std::array<std::string, 7> imu_columns{"t", "gx", "gy", "gz", "ax", "ay", "az"};
	std::array<std::string, 3> wheel_columns{"t", "w_left", "w_right"};
	double time_scale = 1.0;  ///< CSV time column × this = seconds (1e-9 for ns)

	// units and frames (CSV and bags)
	double gyro_scale = 1.0;   ///< × this = rad/s (π/180 for deg/s)
	double accel_scale = 1.0;  ///< × this = m/s² (9.80665 for g)
	Frame imu_frame = Frame::flu;
	WheelUnit wheel_unit = WheelUnit::rad_per_s;
	double left_sign = 1, right_sign = 1;  ///< a side whose "forward" is negative: −1
	long ticks_per_rev = 0;                ///< for WheelUnit::ticks
	double wheel_radius = 0;               ///< [m], for WheelUnit::rim_m_per_s
	Frame reference_frame = Frame::flu;    ///< of the reference's body and world axes

	// ROS bags
	std::string imu_topic;        ///< "": /imu/data, else the bag's only sensor_msgs/Imu topic
	std::string joints_topic;     ///< "": /joint_states, else its only JointState topic
	std::string reference_topic;  ///< nav_msgs/Odometry or geometry_msgs/PoseStamped; "": none
	std::string cloud_topic;      ///< sensor_msgs/PointCloud2; "": none
	/** Wheel joints by name; empty: every joint whose name contains "left" / "right"
	 *  (case-insensitive; several on a side are averaged). */
	std::vector<std::string> left_joints, right_joints;
	bool joint_positions = false;  ///< JointState: positions [rad] instead of velocities
	bool header_stamps = true;     ///< message header stamps (false: the bag's receive times)
	/** The point cloud sensor's pose on the body [x y z m, roll pitch yaw rad] when the bag
	 *  has no /tf_static for its frame. */
	std::vector<double> cloud_pose;

	// a logger that repeats the latest message (sample-and-hold)
	enum class Repeats
	{
		automatic,  ///< drop them in a stream found to be held (recording_checks.h)
		drop,
		keep
	} repeats = Repeats::automatic;
	/** A held value is kept once this long after the last kept one [s]: a standing robot's
	 *  zero wheel speeds go on reaching the filter. */
	double max_hold = 0.25;

	/** Reads the keys of config/import/format.yaml (every key optional). */
	void loadFrom(io::YamlSection& y);
	/** Checks the combination (ticks need ticks_per_rev, rim speed a wheel radius). */
	void validate() const;
};

/** Parses a unit name (rad/s, deg/s, rpm, m/s, rad, deg, ticks) or throws naming `what`. */
WheelUnit wheelUnitFromName(const std::string& name, const std::string& what);
/** "s", "ms", "us", "ns" → the factor to seconds. */
double timeScaleFromName(const std::string& name, const std::string& what);
Frame frameFromName(const std::string& name, const std::string& what);

}  // namespace skidloc::recordings
