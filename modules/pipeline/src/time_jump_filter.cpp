#include <skidloc/pipeline/time_jump_filter.h>

#include <algorithm>
#include <cmath>

namespace skidloc::pipeline
{
bool TimeJumpFilter::accept(double t)
{
	if (!started_ || std::abs(t - newest_) <= max_jump_)
	{
		newest_ = started_ ? std::max(newest_, t) : t;
		started_ = true;
		agreeing_ = 0;
		return true;
	}
	if (agreeing_ > 0 && std::abs(t - candidate_) <= max_jump_)
		++agreeing_;
	else
		candidate_ = t, agreeing_ = 1;
	if (agreeing_ < confirm_) return false;
	newest_ = t;  // the stream moved: from here on it continues there
	agreeing_ = 0;
	return true;
}
}  // namespace skidloc::pipeline
