#pragma once
// The effective track width of a skid-steered robot, learned online from the gyro and the
// wheels (issue 16): the width W_e for which the wheels' speed difference gives the yaw rate,
//
//   k r (ω_R − ω_L) = W_e ω_z,
//
// the "track multiplier" W_e/W that differential-drive users tune by hand. A skid-steered
// robot's wheels slip sideways in a turn, so W_e exceeds the wheel spacing W (1.06 W for
// config/robot.yaml's simulated tyres, 1.3–1.4 W on the kinematic ICR data, about 1.5 W for a
// Pioneer 3-AT after Mandow et al.). The EKF takes its yaw from the gyro and needs no W_e;
// wheel odometry does (docs/equations.md, "The effective track width").
//
// A scalar Kalman filter: each turning sample measures W_e as d/ω_z with a relative spread
// `spread` (W_e changes with the turn and the ground) correlated over `correlation_time`, plus
// a white floor `noise` on d, and W_e drifts as a random walk.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace skidloc::estimation
{
class TrackWidthEstimate
{
public:
	struct Parameters
	{
		double prior_std = 0.5;         ///< σ of the prior, relative to its value [-]
		double walk = 1e-3;             ///< random walk, relative [1/√s]
		double spread = 0.1;            ///< σ of one sample's W_e, relative [-]
		double correlation_time = 1.0;  ///< of a sample's deviation [s]
		/** White noise of d [m/s] (encoder steps, gyro noise): a floor that keeps samples at
		 *  small yaw rates, where d is mostly noise, from counting. */
		double noise = 0.005;
	};

	TrackWidthEstimate() = default;
	/** Starts at `prior` [m]. */
	TrackWidthEstimate(double prior, const Parameters& p)
	    : p_(p), scale_(prior), value_(prior), var_(std::pow(p.prior_std * prior, 2))
	{
	}

	/** The random walk over dt [s]. */
	void predict(double dt) { var_ += std::pow(p_.walk * scale_, 2) * std::max(dt, 0.0); }

	/** One turning sample over dt [s]: d = k r (ω_R − ω_L) [m/s], yaw_rate ω_z [rad/s]. */
	void update(double d, double yaw_rate, double dt)
	{
		if (!(dt > 0) || !std::isfinite(d) || !std::isfinite(yaw_rate) || yaw_rate == 0) return;
		// d = W_e ω_z + ε, σ(ε) = spread W_e |ω_z|, correlated over τ: as white noise its
		// density is 2τσ² (an exponential autocorrelation's at zero frequency), so a sample
		// of dt is worth dt/(2τ) of an independent one.
		const double sd = p_.spread * value_ * std::abs(yaw_rate);
		const double R =
		    sd * sd * std::max(1.0, 2 * p_.correlation_time / dt) + p_.noise * p_.noise;
		const double S = yaw_rate * yaw_rate * var_ + R;
		const double K = var_ * yaw_rate / S;
		value_ += K * (d - value_ * yaw_rate);
		var_ *= 1.0 - K * yaw_rate;
		++samples_;
	}

	double value() const { return value_; }            ///< W_e [m]
	double stddev() const { return std::sqrt(var_); }  ///< [m]
	std::size_t samples() const { return samples_; }   ///< turning samples used

private:
	Parameters p_;
	double scale_ = 1, value_ = 1, var_ = 0;
	std::size_t samples_ = 0;
};

}  // namespace skidloc::estimation
