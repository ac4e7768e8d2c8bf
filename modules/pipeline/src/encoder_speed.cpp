#include <skidloc/pipeline/encoder_speed.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skidloc::pipeline
{
namespace
{
/** b − a of absolute int32 counts, across a wrap-around. */
int64_t ticksBetween(int32_t a, int32_t b)
{
	return static_cast<int32_t>(static_cast<uint32_t>(b) - static_cast<uint32_t>(a));
}
}  // namespace

EncoderSpeed::EncoderSpeed(long ticks_per_rev, double wheel_radius, const Parameters& p)
    : ticks_per_rev_(ticks_per_rev),
      wheel_radius_(wheel_radius),
      p_(p),
      rad_per_tick_(2.0 * M_PI / static_cast<double>(ticks_per_rev))
{
}

void EncoderSpeed::History::push_back(const Reading& r)
{
	if (size_ == buf_.size())
	{
		std::vector<Reading> grown;
		grown.reserve(std::max<std::size_t>(8, 2 * buf_.size()));
		for (std::size_t i = 0; i < size_; ++i) grown.push_back((*this)[i]);
		grown.resize(grown.capacity());
		buf_ = std::move(grown);
		head_ = 0;
	}
	buf_[(head_ + size_) % buf_.size()] = r;
	++size_;
}

double EncoderSpeed::roundingStd(double step, double window) const
{
	return wheel_radius_ * step * rad_per_tick_ / (std::sqrt(6.0) * window);
}

void EncoderSpeed::add(const Reading& r)
{
	// The same reading twice (a rawlog with both a CActionSkidSteerMovement and the
	// CObservationOdometry it was made from) is one reading.
	if (!history_.empty() && history_.back().t == r.t && history_.back().ticks_l == r.ticks_l &&
	    history_.back().ticks_r == r.ticks_r)
		return;
	if (!history_.empty() && history_.back().t >= r.t)
	{
		// A reading that does not follow the last: it replaces what it does not follow, and
		// the chain of increments restarts.
		while (!history_.empty() && history_.back().t >= r.t) history_.pop_back();
		left_ = right_ = Wheel{};
	}
	if (!history_.empty())
	{
		const Reading& prev = history_.back();
		interval_ = r.t - prev.t;
		learnStep(ticksBetween(prev.ticks_l, r.ticks_l), ticksBetween(prev.ticks_r, r.ticks_r),
		          interval_);
	}
	history_.push_back(r);
	// Keep the newest reading at least max_window old, and everything after it.
	while (history_.size() > 2 && r.t - history_[1].t >= p_.max_window + kTimeTolerance)
		history_.pop_front();
	chooseWindow();
	if (window_ > 0 && history_.size() >= 2) ++windowed_;
}

void EncoderSpeed::learnStep(int64_t delta_l, int64_t delta_r, double dt)
{
	// Increments are compared over equal intervals only: intervals so different that the
	// increment changes by a tick from that alone (timestamp jitter, a lost reading) would
	// show as steps.
	const double fastest = static_cast<double>(std::max(std::llabs(delta_l), std::llabs(delta_r)));
	const bool comparable = last_dt_ > 0 && std::abs(dt - last_dt_) * fastest / dt < 1.0;
	for (Wheel* w : {&left_, &right_})
	{
		const int64_t delta = w == &left_ ? delta_l : delta_r;
		if (!comparable) w->delta.reset(), w->change.reset();
		if (w->delta)
		{
			const int64_t change = delta - *w->delta;  // acceleration plus rounding
			if (w->change)
			{
				// Constant acceleration cancels; what is left is the rounding (and jerk).
				const int64_t E = std::llabs(change - *w->change);
				compared_ += delta != 0 || *w->delta != 0;  // a wheel at rest says nothing
				if (E >= 5 && E < kBins)
				{
					++jumps_[static_cast<std::size_t>(E)];
					smallest_jump_ = std::min(smallest_jump_, static_cast<int>(E));
					largest_jump_ = std::max(largest_jump_, static_cast<int>(E));
					jumps_changed_ = true;
				}
			}
			w->change = change;
		}
		w->delta = delta;
	}
	last_dt_ = dt;
}

void EncoderSpeed::chooseWindow()
{
	// The step follows the histogram, at most every kStepEvery readings once found (it is
	// a property of the encoder and settles within seconds).
	++since_step_;
	if (jumps_changed_ && (!coarse() || since_step_ >= kStepEvery))
		findStep(), jumps_changed_ = false, since_step_ = 0;
	// The shortest window whose rounding σ is within quantisation_std: roundingStd ∝ 1/window.
	const double needed = roundingStd(step_, 1.0) / p_.quantisation_std;
	window_ = interval_ > 0 && needed > interval_ + kTimeTolerance ? std::min(needed, p_.max_window)
	                                                               : 0.0;
}

void EncoderSpeed::findStep()
{
	const double found_step = step_;
	const bool found = coarse();
	step_ = 1.0;
	if (smallest_jump_ >= kMinJump && smallest_jump_ < kBins)
	{
		// The cluster of one step: q ± 4 (each increment is a multiple of q to within 1 tick
		// for firmware that scales the encoder's own counts), within 8 of its smallest member.
		double n = 0, sum = 0;
		for (int e = smallest_jump_; e < std::min(kBins, smallest_jump_ + 9); ++e)
		{
			const double c = jumps_[static_cast<std::size_t>(e)];
			n += c;
			sum += e * c;
		}
		// A step is the rounding of every reading that crosses one, a large share of them;
		// a jerk (the corner of a planner's acceleration profile) is a few readings in
		// thousands. Once found it stays: an encoder's resolution does not change during a
		// run, while a long drive at a speed that seldom crosses a step dilutes its share.
		if (n >= static_cast<double>(kMinCluster) &&
		    (found || n >= kMinShare * static_cast<double>(compared_)))
		{
			// Refined with the clusters of its multiples (2q, 3q, ...): the rounding's ±4
			// ticks then count less.
			const double q0 = sum / n;
			double ticks = 0, steps = 0;
			for (int e = smallest_jump_; e <= largest_jump_; ++e)
			{
				const double k = std::round(e / q0);
				const double c = jumps_[static_cast<std::size_t>(e)];
				if (k >= 1 && std::abs(e - k * q0) <= 4.5) ticks += e * c, steps += k * c;
			}
			step_ = ticks / steps;
		}
	}
	// Nor does a stray E below the step (which becomes the smallest one seen) undo it.
	if (found && !coarse()) step_ = found_step;
}

const EncoderSpeed::Reading* EncoderSpeed::from() const
{
	if (history_.size() < 2) return nullptr;
	const std::size_t newest = history_.size() - 1;
	if (window_ <= 0) return &history_[newest - 1];
	const double t = history_[newest].t;
	for (std::size_t j = newest; j-- > 0;)
		if (t - history_[j].t >= window_ - kTimeTolerance) return &history_[j];
	return &history_.front();
}

std::optional<std::pair<double, double>> EncoderSpeed::speeds() const
{
	const Reading* a = from();
	if (!a) return std::nullopt;
	return speedsBetween(*a, history_.back());
}

std::pair<double, double> EncoderSpeed::speedsBetween(const Reading& a, const Reading& b) const
{
	const double T = b.t - a.t;
	return {ticksBetween(a.ticks_l, b.ticks_l) * rad_per_tick_ / T,
	        ticksBetween(a.ticks_r, b.ticks_r) * rad_per_tick_ / T};
}

std::optional<std::string> EncoderSpeed::warning() const
{
	if (!coarse()) return std::nullopt;
	char b[320];
	std::snprintf(b, sizeof b,
	              "wheel encoders: the tick counts move in steps of %.1f ticks (about %.0f per "
	              "wheel revolution; robot.yaml says %ld): ",
	              step_, static_cast<double>(ticks_per_rev_) / step_, ticks_per_rev_);
	std::string w = b;
	if (window_ > 0)
		std::snprintf(b, sizeof b,
		              "wheel speeds are differentiated over %.2f s instead of one "
		              "reading",
		              window_);
	else
		std::snprintf(b, sizeof b, "one reading still keeps the rounding within %g m/s",
		              p_.quantisation_std);
	return w + b;
}

}  // namespace skidloc::pipeline
