#pragma once
// Model-mismatch knobs of a scenario (`mismatch:`), each off by default: the data a real robot
// produces differs from what its robot.yaml says, and an estimator must hold up when it does.

#include <skidloc/io/robot_config.h>
#include <skidloc/io/yaml_section.h>

#include <Eigen/Core>
#include <random>

namespace skidloc::sim
{
struct Mismatch
{
	double wheel_radius_scale = 1.0;  ///< the simulated robot's r / robot.yaml's [-]
	double track_width_scale = 1.0;   ///< the simulated robot's W / robot.yaml's [-]
	/** The IMU's true mounting rotation in B, roll, pitch, yaw [rad], and its true position
	 *  minus robot.yaml's [m]; the rawlog's sensorPose keeps robot.yaml's. */
	Eigen::Vector3d imu_misalignment = Eigen::Vector3d::Zero();
	Eigen::Vector3d imu_offset = Eigen::Vector3d::Zero();
	/** Encoder readings lost: this fraction of them [-], in bursts of this many readings. */
	double encoder_dropout = 0.0;
	int encoder_dropout_burst = 1;
	/** The encoders' real resolution [ticks per wheel revolution]; readings are still
	 *  reported in robot.yaml's ticks. 0: robot.yaml's. */
	long encoder_ticks_per_rev = 0;

	/** Reads `mismatch:` (angles in degrees there); validated. */
	static Mismatch load(io::YamlSection s);
	/** The robot that is really simulated: robot.yaml's with the geometry scaled and the IMU
	 *  where it really is. */
	io::RobotConfig trueRobot(const io::RobotConfig& nominal) const;
	/** Body-frame specific force and rate → what the misaligned IMU reports. */
	void toImuFrame(Eigen::Vector3d& accel, Eigen::Vector3d& gyro) const;
};

/** Which encoder readings are lost, from its own random engine (so that the other sensors'
 *  noise does not change when dropouts are switched on). */
class EncoderDropouts
{
public:
	EncoderDropouts(const Mismatch& m, unsigned long seed);
	/** Whether the next reading is lost. */
	bool drop();

private:
	double start_probability_;
	int burst_, left_ = 0;
	std::mt19937_64 rng_;
	std::uniform_real_distribution<double> u_{0.0, 1.0};
};

}  // namespace skidloc::sim
