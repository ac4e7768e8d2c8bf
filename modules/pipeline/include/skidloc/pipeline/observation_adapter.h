#pragma once
// Turns MRPT observations and actions into the estimator's samples (estimation/samples.h):
// CObservationIMU → ImuSample; CObservationOdometry (encoder ticks, else velocities, else
// odometry poses), CActionSkidSteerMovement → WheelSpeedSample; CActionRobotMovement2D →
// OdometryIncrementSample. Bad samples are not passed on but counted by reason.

#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>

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
	explicit ObservationAdapter(const io::RobotConfig& robot) : robot_(robot) {}

	/** A sample from an observation, or nothing (not a motion/IMU source, or skipped). */
	std::optional<Sample> fromObservation(const mrpt::obs::CObservation& obs);
	std::optional<Sample> fromAction(const mrpt::obs::CAction& act);

	/** Skipped samples by reason ("non_finite", "non_positive_interval", ...). */
	const std::map<std::string, std::size_t>& skipped() const { return skipped_; }
	void skip(const std::string& reason) { ++skipped_[reason]; }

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
	std::map<std::string, std::size_t> skipped_;

	std::optional<Sample> fromOdometry(const mrpt::obs::CObservationOdometry& o);
	bool checkInterval(double dt);
};

/** Seconds since the epoch of an MRPT timestamp; kUnknownTime if invalid. */
double toSeconds(const mrpt::Clock::time_point& t);

}  // namespace skidloc::pipeline
