#pragma once
// A reference trajectory in the plane, as arrays: time, x, y and the yaw unwrapped (what the
// slide labeller and the effective-geometry estimate both walk along).

#include <skidloc/io/tum_writer.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace skidloc::eval
{
/** The yaw of q, ZYX (the angle of the body's x axis in the plane, as eval::yawOf gives it up
 *  to rounding). */
inline double planarYaw(const Eigen::Quaterniond& q)
{
	return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

struct PlanarTrack
{
	std::vector<double> t, x, y, yaw;  ///< yaw unwrapped [rad]

	explicit PlanarTrack(const std::vector<io::StampedPose>& ref)
	{
		for (const auto& p : ref)
		{
			double a = planarYaw(p.orientation);
			if (!yaw.empty()) a = yaw.back() + std::remainder(a - yaw.back(), 2 * M_PI);
			t.push_back(p.t), x.push_back(p.position.x()), y.push_back(p.position.y()),
			    yaw.push_back(a);
		}
	}
};
}  // namespace skidloc::eval
