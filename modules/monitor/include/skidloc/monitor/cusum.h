#pragma once
// A two-sided CUSUM (Page's test) over a normalised evidence stream z, in time: a slide shows
// as the lateral constraint's residual staying on one side, several of the filter's own σ out,
// for a while; noise and a turn entry's transient do not stay there. In units of σ, the same
// thresholds carry across robots, rates and terrains (issue 33):
//
//   g⁺ ← max(0, g⁺ + (z − k) Δt),  g⁻ ← max(0, g⁻ + (−z − k) Δt)     [σ·s]
//
// raised when g⁺ or g⁻ exceeds h (each capped at 2h), cleared when both have been 0 for
// `clear_time`. The onset is
// estimated as the last time the raising side left zero (Page's change-point estimate), not the
// time the threshold was crossed: the alert says when the slide began.

#include <algorithm>
#include <cmath>
#include <optional>

namespace skidloc::monitor
{
class Cusum
{
public:
	struct Parameters
	{
		double reference = 1.0;   ///< k [σ]: evidence below this counts against a slide
		double threshold = 0.5;   ///< h [σ·s]: e.g. 3σ for 0.25 s, 2σ for 0.5 s
		double clear_time = 0.3;  ///< both sums at 0 this long to clear [s]
		double max_step = 0.5;    ///< a longer step between samples restarts the sums [s]
	};

	Cusum() = default;
	explicit Cusum(const Parameters& p) : p_(p) {}

	struct Transition
	{
		bool raised;  ///< true: raised (onset, t); false: cleared at t
		double onset, t;
	};

	/** One sample of the evidence at t [s]; NaN: none (not moving, no constraint applied),
	 *  which restarts the sums. */
	std::optional<Transition> update(double t, double z)
	{
		const double dt = last_t_ ? t - *last_t_ : 0.0;
		last_t_ = t;
		if (!std::isfinite(z) || dt > p_.max_step || dt < 0)
		{
			restart(t);
			return clear(t);
		}
		step(pos_, pos_onset_, z, dt, t);
		step(neg_, neg_onset_, -z, dt, t);
		if (!active_ && (pos_ > p_.threshold || neg_ > p_.threshold))
		{
			active_ = true;
			zero_since_ = NAN;
			return Transition{true, pos_ > p_.threshold ? pos_onset_ : neg_onset_, t};
		}
		if (active_ && pos_ == 0 && neg_ == 0) return clear(t);
		if (active_) zero_since_ = NAN;
		return std::nullopt;
	}

	bool active() const { return active_; }
	double statistic() const { return std::max(pos_, neg_); }  ///< [σ·s]

private:
	Parameters p_;
	double pos_ = 0, neg_ = 0, pos_onset_ = 0, neg_onset_ = 0;
	std::optional<double> last_t_;
	double zero_since_ = NAN;  ///< since when both sums are 0 while active (NaN: they are not)
	bool active_ = false;

	void step(double& g, double& onset, double z, double dt, double t)
	{
		// capped at twice the threshold, so that a long slide clears within 2h/(k − z) of
		// its end
		const double before = g;
		g = std::clamp(g + (z - p_.reference) * dt, 0.0, 2 * p_.threshold);
		if (before == 0 && g > 0) onset = t - dt;  // it left zero within this step
	}
	void restart(double t)
	{
		pos_ = neg_ = 0;
		pos_onset_ = neg_onset_ = t;
	}
	std::optional<Transition> clear(double t)
	{
		if (!active_) return std::nullopt;
		if (std::isnan(zero_since_)) zero_since_ = t;
		if (t - zero_since_ < p_.clear_time) return std::nullopt;
		active_ = false;
		return Transition{false, zero_since_, zero_since_};
	}
};

}  // namespace skidloc::monitor
