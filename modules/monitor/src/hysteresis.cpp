#include <skidloc/monitor/hysteresis.h>

namespace skidloc::monitor
{
std::optional<Hysteresis::Transition> Hysteresis::update(double t, double v)
{
	if (!active_)
	{
		if (v <= raise_)
		{
			above_since_.reset();
			return std::nullopt;
		}
		if (!above_since_) above_since_ = t;
		if (t - *above_since_ < min_duration_) return std::nullopt;
		active_ = true;
		below_since_.reset();
		return Transition{true, *above_since_};
	}
	if (v >= clear_)
	{
		below_since_.reset();
		return std::nullopt;
	}
	if (!below_since_) below_since_ = t;
	if (t - *below_since_ < clear_duration_) return std::nullopt;
	active_ = false;
	above_since_.reset();
	return Transition{false, *below_since_};
}
}  // namespace skidloc::monitor
