#pragma once
// Turns MRPT observations and actions into the estimator's samples (estimation/samples.h):
// CObservationIMU → ImuSample; CObservationOdometry (encoder ticks, else velocities, else
// odometry poses), CActionSkidSteerMovement → WheelSpeedSample; CActionRobotMovement2D →
// OdometryIncrementSample. Bad samples are not passed on but counted by reason.

#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/pipeline/encoder_speed.h>

#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <map>
#include <optional>
#include <string>
#include <variant>

namespace skidloc::pipeline
{
using Sample = std::variant<estimation::ImuSample, estimation::WheelSpeedSample,
                            estimation::OdometryIncrementSample>;

/** Marks a sample whose time is not known (an action without timestamp in an
 *  actions/sensory-frames rawlog): the replay stamps it with the next observation's time. */
constexpr double kUnknownTime = -1.0;

class ObservationAdapter
{
public:
	ObservationAdapter(const io::RobotConfig& robot, const EncoderSpeed::Parameters& wheel_speeds)
	    : robot_(robot), encoders_(robot.encoder_ticks_per_rev, robot.wheel_radius, wheel_speeds)
	{
	}

	/** A sample from an observation, or nothing (not a motion/IMU source, or skipped). */
	std::optional<Sample> fromObservation(const mrpt::obs::CObservation& obs);
	std::optional<Sample> fromAction(const mrpt::obs::CAction& act);

	/** Samples skipped, by reason (summary.json's "skipped"). */
	struct Skipped
	{
		std::size_t non_finite = 0, non_positive_interval = 0, imu_missing_fields = 0,
		            odometry_without_pose_change = 0, time_jump = 0;
		/** (summary.json key, count), in the key order of summary.json. */
		template <class F>
		void forEach(F&& f) const
		{
			f("imu_missing_fields", imu_missing_fields);
			f("non_finite", non_finite);
			f("non_positive_interval", non_positive_interval);
			f("odometry_without_pose_change", odometry_without_pose_change);
			f("time_jump", time_jump);
		}
	};
	const Skipped& skipped() const { return skipped_; }
	/** Wheel speeds from tick counts: the encoders' step and the window (summary.json). */
	const EncoderSpeed& encoders() const { return encoders_; }
	/** A sample the pipeline skipped for a reason of its own (a time jump). */
	void skipTimeJump() { ++skipped_.time_jump; }

private:
	io::RobotConfig robot_;
	/** What the previous odometry reading contributes to the next interval (a copy of the
	 *  whole observation would allocate its label string at every sample). */
	struct OdometryReading
	{
		mrpt::Clock::time_point timestamp;
		bool has_ticks = false;
		int32_t ticks_l = 0, ticks_r = 0;
		mrpt::poses::CPose2D pose;
	};
	std::optional<OdometryReading> last_odom_;
	EncoderSpeed encoders_;
	Skipped skipped_;

	std::optional<Sample> fromOdometry(const mrpt::obs::CObservationOdometry& o);
	bool checkInterval(double dt);
};

/** Seconds since the epoch of an MRPT timestamp; kUnknownTime if invalid. */
double toSeconds(const mrpt::Clock::time_point& t);

}  // namespace skidloc::pipeline
