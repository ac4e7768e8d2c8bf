#pragma once
// Checks of robot.yaml against the data it is used with: a robot description that disagrees
// with the rawlog biases the estimate silently unless someone says so. Each check produces at
// most one warning, with the measured numbers:
// - the IMU's mounting: robot.yaml's imu position (what the estimator uses) against the
//   rawlog's CObservationIMU::sensorPose;
// - the geometry: the yaw rate the wheels imply with robot.yaml's r and W, r(ω_R − ω_L)/W,
//   against the gyro's. On a skid-steered robot the wheels claim more turning than happens
//   (the tracks' ICRs lie outside the wheels, ratio 1 to about 2.5); a ratio below 0.8 or
//   above 4 means r, W or the encoder ticks in robot.yaml do not describe this robot;
// - the rates: the IMU's and the wheels' median sample rates against what the filter needs
//   (kMinImuRate, kMinWheelRate; docs/howto-import.md "Rates the filter needs", docs/results.md
//   "Rates").

#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>

#include <mrpt/poses/CPose3D.h>

#include <optional>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
class DataChecks
{
public:
	explicit DataChecks(const io::RobotConfig& robot) : robot_(robot) {}

	/** The first IMU observation's mounting pose (later ones are not compared). */
	void onImuMounting(const mrpt::poses::CPose3D& sensor_pose);
	void onImu(const estimation::ImuSample& s);
	void onWheels(const estimation::WheelSpeedSample& s);

	/** The warnings so far (the geometry one once enough turning was seen). */
	std::vector<std::string> warnings() const;
	/** Median of r(ω_R − ω_L)/W over the gyro's yaw rate while turning, if measured. */
	std::optional<double> yawRateRatio() const;

	static constexpr double kMinYawRate = 0.3;       ///< turning [rad/s]
	static constexpr std::size_t kMinSamples = 250;  ///< 2 s at 125 Hz
	/** Below these the filter's accuracy falls off (docs/results.md "Rates the filter
	 *  needs"): a warning in summary.json [Hz]. */
	static constexpr double kMinImuRate = 10.0, kMinWheelRate = 5.0;

	/** Median rate of the samples seen [Hz] (the wheels' while they turn), 0 with fewer
	 *  than two. */
	double imuRate() const { return imu_rate_.rate(); }
	double wheelRate() const { return wheel_rate_.rate(); }

private:
	/** The median of a stream's last kKept sample intervals (gaps of more than 1 s left out). */
	class RateMeter
	{
	public:
		void add(double t);
		/** The next sample starts a new span (no interval to the one before). */
		void pause();
		double rate() const;

	private:
		static constexpr std::size_t kKept = 2048;
		std::vector<float> intervals_;  ///< a ring of the last kKept
		std::size_t next_ = 0;
		double last_ = -1;
	};

	io::RobotConfig robot_;
	RateMeter imu_rate_, wheel_rate_;
	bool mounting_seen_ = false;
	std::string mounting_warning_;
	std::optional<estimation::WheelSpeedSample> wheels_;
	std::vector<float> ratios_;  ///< bounded: see onImu
};

}  // namespace skidloc::pipeline
