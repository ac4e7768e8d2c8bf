#include <skidloc/io/rawlog_items.h>
#include <skidloc/pipeline/time_orderer.h>

#include <algorithm>

namespace skidloc::pipeline
{
double sampleTime(const Sample& s)
{
	return std::visit([](const auto& x) { return x.t; }, s);
}

void TimeOrderer::push(const Sample& s, const std::function<void(const Sample&)>& out)
{
	const double t = sampleTime(s);
	if (t < released_)
	{
		if (pass_late_)
			++passed_late_, out(s);
		else
			++late_;
		return;
	}
	const int rank =
	    std::holds_alternative<estimation::ImuSample>(s) ? io::kImuRank : io::kWheelRank;
	q_.push({t, rank, seq_++, s});
	newest_ = std::max(newest_, t);
	seen_[rank] = true;
	const double window = (start_window_ >= 0 && !(seen_[0] && seen_[1])) ? start_window_ : window_;
	while (!q_.empty() && q_.top().t <= newest_ - window)
	{
		released_ = q_.top().t;
		out(q_.top().s);
		q_.pop();
	}
}

void TimeOrderer::flush(const std::function<void(const Sample&)>& out)
{
	while (!q_.empty())
	{
		released_ = q_.top().t;
		out(q_.top().s);
		q_.pop();
	}
}
}  // namespace skidloc::pipeline
