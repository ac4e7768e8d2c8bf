#pragma once
// A raise/clear detector with minimum durations: raised once the evidence has stayed above
// the raise threshold for `min_duration`, cleared once it has stayed below the clear
// threshold for `clear_duration`. The raise time reported is when the evidence first crossed.

#include <optional>

namespace skidloc::monitor
{
class Hysteresis
{
public:
	Hysteresis(double raise, double clear, double min_duration, double clear_duration)
	    : raise_(raise), clear_(clear), min_duration_(min_duration), clear_duration_(clear_duration)
	{
	}

	struct Transition
	{
		bool raised;  ///< true: raised at `t`; false: cleared at `t`
		double t;
	};
	/** Feeds one value at time t [s]; returns a transition when one happens. */
	std::optional<Transition> update(double t, double value);
	bool active() const { return active_; }
	/** The raise's minimum duration from now on [s] (the data's rate can lengthen it). */
	void setMinDuration(double d) { min_duration_ = d; }

private:
	double raise_, clear_, min_duration_, clear_duration_;
	bool active_ = false;
	std::optional<double> above_since_, below_since_;
};
}  // namespace skidloc::monitor
