#pragma once
// Knowing when the robot stands still, from its wheels: the moments at which the IMU's biases
// can be measured (the gyro then reads its bias, the velocity is zero), and the static
// alignment at the start of a run.

#include <skidloc/estimation/samples.h>

#include <Eigen/Core>
#include <optional>

namespace skidloc::estimation
{
/** Tracks whether both sides' wheels have stood still long enough to trust a zero velocity. */
class StandstillDetector
{
public:
	struct Parameters
	{
		double max_wheel_speed = 1e-3;  ///< both |ω| below this count as still [rad/s]
		double settle_time = 0.2;       ///< still for this long before it counts [s]
		double wheel_timeout = 0.1;     ///< wheel data older than this says nothing [s]
	};

	StandstillDetector() = default;
	explicit StandstillDetector(const Parameters& p) : p_(p) {}

	void onWheels(const WheelSpeedSample& s);
	/** Whether there is fresh wheel data at time t [s]. */
	bool wheelsKnown(double t) const;
	/** Still at time t: fresh wheel data, zero for at least settle_time. */
	bool still(double t) const;
	/** Fresh wheel data at time t says the wheels turn. */
	bool moving(double t) const;

private:
	Parameters p_;
	std::optional<WheelSpeedSample> last_;
	double still_since_ = -1;  ///< start of the current still period [s], −1: moving
};

/** The static alignment at the start of a run: the IMU's means while the robot stands still
 *  (at most `duration`). Samples before the first wheel data are kept provisionally, and
 *  dropped if the wheels then say the robot moves. */
class StaticAlignment
{
public:
	StaticAlignment(double duration, int min_samples) : duration_(duration), min_(min_samples) {}

	/** Feeds one IMU sample; `wheels` is what the detector says at its time. Returns true
	 *  exactly once, when the alignment has ended with enough samples to use. */
	bool add(const ImuSample& s, const StandstillDetector& wheels);
	bool active() const { return active_; }
	Eigen::Vector3d meanAccel() const { return acc_ / n_; }
	Eigen::Vector3d meanGyro() const { return gyro_ / n_; }
	/** The variance of meanGyro() / meanAccel() from the samples' own scatter (their
	 *  variance over n, averaged over the axes): what the means are known to when the IMU is
	 *  noisier than configured. 0 with fewer than 2 samples. */
	double gyroMeanVariance() const { return meanVariance(gyro_, gyro2_); }
	double accelMeanVariance() const { return meanVariance(acc_, acc2_); }
	int samples() const { return n_; }

private:
	double duration_;
	int min_;
	bool active_ = true;
	bool confirmed_ = false;  ///< some wheel data said still
	double start_ = -1;
	Eigen::Vector3d acc_ = Eigen::Vector3d::Zero(), gyro_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d acc2_ = Eigen::Vector3d::Zero(), gyro2_ = Eigen::Vector3d::Zero();
	int n_ = 0;

	double meanVariance(const Eigen::Vector3d& sum, const Eigen::Vector3d& sum2) const
	{
		if (n_ < 2) return 0.0;
		const Eigen::Vector3d var = (sum2 - sum.cwiseProduct(sum) / n_) / (n_ - 1);
		return var.cwiseMax(0.0).mean() / n_;
	}
};

}  // namespace skidloc::estimation
