#pragma once
// The slide gate of the body-velocity pseudo-measurements. A constraint (6), (8) is a model
// of the ground contact: while the robot slides it is wrong for seconds, not for one sample.
// The gate follows the joint normalised innovation squared (NIS) of the horizontal
// constraints through a low-pass and reports a slide while that stays above what the
// filter's own covariance allows, with hysteresis (docs/equations.md, "The slide gate").

#include <algorithm>
#include <cstddef>

namespace skidloc::estimation
{
class ConstraintGate
{
public:
	struct Parameters
	{
		double raise = 9.0;          ///< a slide starts when the smoothed NIS exceeds this; 0: off
		double clear = 4.0;          ///< ... and ends below this (≤ raise)
		double time_constant = 0.1;  ///< low-pass of the NIS [s]
		/** A slide ends after this long at the latest [s], and no new one starts for
		 *  `holdoff` [s] after one ended: slides last seconds, and an IMU alone drifts, so
		 *  the constraints must come back (without this, a model residual that the drifting
		 *  IMU keeps up would hold the gate open for ever). */
		double max_duration = 3.0, holdoff = 1.0;
	};

	ConstraintGate() = default;
	explicit ConstraintGate(const Parameters& p) : p_(p) {}

	/** Feeds this step's NIS (before applying the measurements) over dt [s]; returns whether
	 *  the robot slides. */
	bool sliding(double nis, double dt)
	{
		if (p_.raise <= 0) return false;
		const double a = p_.time_constant > 0 ? std::min(1.0, dt / p_.time_constant) : 1.0;
		smoothed_ += a * (std::min(nis, 1e6) - smoothed_);
		since_ += dt;
		if (!sliding_ && smoothed_ > p_.raise && since_ >= p_.holdoff)
			sliding_ = true, ++slides_, since_ = 0;
		else if (sliding_ && (smoothed_ < p_.clear || since_ >= p_.max_duration))
		{
			sliding_ = false;
			timeouts_ += smoothed_ >= p_.clear;
			since_ = 0;
		}
		return sliding_;
	}
	std::size_t slides() const { return slides_; }
	/** Slides ended by max_duration. */
	std::size_t timeouts() const { return timeouts_; }
	double smoothedNis() const { return smoothed_; }

private:
	Parameters p_;
	double smoothed_ = 0;
	bool sliding_ = false;
	double since_ = 1e9;  ///< since the last start or end [s]
	std::size_t slides_ = 0, timeouts_ = 0;
};

}  // namespace skidloc::estimation
