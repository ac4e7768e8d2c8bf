#pragma once
// Recent poses of the body frame B in the world, for the pose at a range observation's
// timestamp: position interpolated linearly, attitude by slerp, between the two estimates
// around it. Times outside the kept history are outside the trajectory.

#include <skidloc/io/tum_writer.h>

#include <deque>
#include <optional>

namespace skidloc::mapping
{
using io::StampedPose;

class PoseHistory
{
public:
	/** Keeps the poses of the last `horizon` seconds (< 0: all). */
	explicit PoseHistory(double horizon = 10.0) : horizon_(horizon) {}

	/** Appends a pose; one not after the last is ignored (returns false). */
	bool push(const StampedPose& p);
	/** The pose at `t`, or nullopt when t is before the first or after the last kept pose. */
	std::optional<StampedPose> at(double t) const;

	bool empty() const { return poses_.empty(); }
	double first() const { return poses_.front().t; }
	double last() const { return poses_.back().t; }

private:
	double horizon_;
	std::deque<StampedPose> poses_;
};

/** Linear/slerp interpolation between a (s = 0) and b (s = 1). */
StampedPose interpolate(const StampedPose& a, const StampedPose& b, double t);

}  // namespace skidloc::mapping
