#include <skidloc/pipeline/data_checks.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skidloc::pipeline
{
namespace
{
std::string fmt(const char* f, double a, double b, double c)
{
	char buf[96];
	std::snprintf(buf, sizeof buf, f, a, b, c);
	return buf;
}
}  // namespace

void DataChecks::onImuMounting(const mrpt::poses::CPose3D& p)
{
	if (mounting_seen_) return;
	mounting_seen_ = true;
	const Eigen::Vector3d data(p.x(), p.y(), p.z()), yaml = robot_.imu_position;
	const double angle = std::max({std::abs(p.yaw()), std::abs(p.pitch()), std::abs(p.roll())});
	const bool placed = (data - yaml).norm() > 0.01, turned = angle > 1.0 * M_PI / 180;
	// A sensorPose of zero is what drivers write when they do not know: no disagreement.
	if (data.isZero() && angle == 0) return;
	if (!placed && !turned) return;
	mounting_warning_ = "IMU mounting: robot.yaml puts the IMU at " +
	                    fmt("(%.3f, %.3f, %.3f) m", yaml.x(), yaml.y(), yaml.z()) +
	                    ", the rawlog's sensorPose at " +
	                    fmt("(%.3f, %.3f, %.3f) m", data.x(), data.y(), data.z());
	if (turned)
		mounting_warning_ +=
		    fmt(" turned by (%.1f, %.1f, %.1f) deg (roll, pitch, yaw)", p.roll() * 180 / M_PI,
		        p.pitch() * 180 / M_PI, p.yaw() * 180 / M_PI);
	mounting_warning_ += "; using robot.yaml's position and the IMU's own axes as the body's";
}

void DataChecks::RateMeter::add(double t)
{
	if (last_ >= 0 && t > last_ && t - last_ <= 1.0)
	{
		if (intervals_.size() < kKept)
			intervals_.push_back(static_cast<float>(t - last_));
		else
			intervals_[next_] = static_cast<float>(t - last_), next_ = (next_ + 1) % kKept;
	}
	last_ = t;
}

void DataChecks::RateMeter::pause()
{
	last_ = -1;
}

double DataChecks::RateMeter::rate() const
{
	if (intervals_.empty()) return 0.0;
	std::vector<float> v = intervals_;
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	return v[v.size() / 2] > 0 ? 1.0 / v[v.size() / 2] : 0.0;
}

void DataChecks::onWheels(const estimation::WheelSpeedSample& s)
{
	wheels_ = s;
	// The rate while the wheels turn: a logger may repeat a standing robot's zeros slowly.
	if (s.omega_l != 0 || s.omega_r != 0)
		wheel_rate_.add(s.t);
	else
		wheel_rate_.pause();
}

void DataChecks::onImu(const estimation::ImuSample& s)
{
	imu_rate_.add(s.t);
	if (!wheels_ || std::abs(s.t - wheels_->t) > 0.1) return;
	const double gyro = s.gyro_body.z();
	if (std::abs(gyro) < kMinYawRate) return;
	const double r = robot_.wheel_radius, W = robot_.track_width;
	const double wheels = r * (wheels_->omega_r - wheels_->omega_l) / W;
	// Keep memory bounded on a long log: after 20,000 samples keep every other one.
	if (ratios_.size() >= 20000)
	{
		for (std::size_t i = 0; i < ratios_.size() / 2; ++i) ratios_[i] = ratios_[2 * i];
		ratios_.resize(ratios_.size() / 2);
	}
	ratios_.push_back(static_cast<float>(wheels / gyro));
}

std::optional<double> DataChecks::yawRateRatio() const
{
	if (ratios_.size() < kMinSamples) return std::nullopt;
	std::vector<float> v = ratios_;
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	return v[v.size() / 2];
}

std::vector<std::string> DataChecks::warnings() const
{
	std::vector<std::string> w;
	if (!mounting_warning_.empty()) w.push_back(mounting_warning_);
	if (const auto q = yawRateRatio();
	    q && (*q < io::kPlausibleTrackMultiplierMin || *q > io::kPlausibleTrackMultiplierMax))
	{
		char buf[320];
		std::snprintf(buf, sizeof buf,
		              "robot geometry: the wheels imply %.2f times the gyro's yaw rate while "
		              "turning (median of %zu samples; a skid-steered robot gives 1 to about "
		              "2.5): wheel_radius, track_width or encoder_ticks_per_rev in robot.yaml "
		              "do not describe this robot",
		              *q, ratios_.size());
		w.push_back(buf);
	}
	const auto slow = [&](const char* what, double rate, double need)
	{
		if (rate <= 0 || rate >= need) return;
		char buf[240];
		std::snprintf(
		    buf, sizeof buf,
		    "rates: the %s runs at %.1f Hz (median interval), below the %.0f Hz the "
		    "filter needs to keep its accuracy (docs/howto-import.md, \"Rates the filter needs\")",
		    what, rate, need);
		w.push_back(buf);
	};
	slow("IMU", imuRate(), kMinImuRate);
	slow("wheel data", wheelRate(), kMinWheelRate);
	return w;
}

}  // namespace skidloc::pipeline
