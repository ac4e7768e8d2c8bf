#include <skidloc/mapping/pose_history.h>

#include <algorithm>

namespace skidloc::mapping
{
StampedPose interpolate(const StampedPose& a, const StampedPose& b, double t)
{
	const double dt = b.t - a.t;
	const double s = dt > 0 ? std::clamp((t - a.t) / dt, 0.0, 1.0) : 0.0;
	StampedPose p;
	p.t = t;
	p.position = a.position + s * (b.position - a.position);
	p.orientation = a.orientation.slerp(s, b.orientation).normalized();
	return p;
}

bool PoseHistory::push(const StampedPose& p)
{
	if (!poses_.empty() && p.t <= poses_.back().t) return false;
	poses_.push_back(p);
	if (horizon_ >= 0)
		while (poses_.size() > 2 && poses_.front().t < p.t - horizon_) poses_.pop_front();
	return true;
}

std::optional<StampedPose> PoseHistory::at(double t) const
{
	if (poses_.empty() || t < poses_.front().t || t > poses_.back().t) return std::nullopt;
	const auto it = std::lower_bound(poses_.begin(), poses_.end(), t,
	                                 [](const StampedPose& p, double v) { return p.t < v; });
	if (it->t == t || it == poses_.begin()) return *it;
	return interpolate(*std::prev(it), *it, t);
}

}  // namespace skidloc::mapping
