#include <skidloc/estimation/standstill.h>

#include <cmath>

namespace skidloc::estimation
{
void StandstillDetector::onWheels(const WheelSpeedSample& s)
{
	const bool zero =
	    std::abs(s.omega_l) < p_.max_wheel_speed && std::abs(s.omega_r) < p_.max_wheel_speed;
	if (!zero)
		still_since_ = -1;
	else if (still_since_ < 0)
		still_since_ = s.t - s.dt;  // the mean speed over (t − dt, t] was zero
	last_ = s;
}

bool StandstillDetector::wheelsKnown(double t) const
{
	return last_ && std::abs(t - last_->t) <= p_.wheel_timeout;
}

bool StandstillDetector::still(double t) const
{
	return wheelsKnown(t) && still_since_ >= 0 && t - still_since_ >= p_.settle_time;
}

bool StandstillDetector::moving(double t) const
{
	return wheelsKnown(t) && still_since_ < 0;
}

bool StaticAlignment::add(const ImuSample& s, const StandstillDetector& wheels)
{
	if (!active_) return false;
	if (start_ < 0) start_ = s.t;
	// Wheel data starts a reading or two after the IMU (speeds need two encoder readings):
	// until it comes, samples count provisionally.
	if (wheels.moving(s.t) || s.t - start_ > duration_)
	{
		active_ = false;
		return confirmed_ && n_ >= min_;
	}
	if (wheels.wheelsKnown(s.t)) confirmed_ = true;
	acc_ += s.accel_body;
	gyro_ += s.gyro_body;
	acc2_ += s.accel_body.cwiseProduct(s.accel_body);
	gyro2_ += s.gyro_body.cwiseProduct(s.gyro_body);
	++n_;
	return false;
}

}  // namespace skidloc::estimation
