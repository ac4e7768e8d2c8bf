#include <skidloc/sim/world.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace skidloc::sim
{
double World::raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) const
{
	double best = std::numeric_limits<double>::infinity();
	for (const auto& pl : planes)
	{
		const double den = pl.normal.dot(d);
		if (std::abs(den) < 1e-12) continue;
		const double t = pl.normal.dot(pl.point - o) / den;
		if (t > 1e-9) best = std::min(best, t);
	}
	for (const auto& b : boxes)
	{
		// Slab method.
		double t0 = 0, t1 = std::numeric_limits<double>::infinity();
		bool miss = false;
		for (int k = 0; k < 3 && !miss; ++k)
		{
			if (std::abs(d[k]) < 1e-12)
			{
				if (o[k] < b.min[k] || o[k] > b.max[k]) miss = true;
				continue;
			}
			double a = (b.min[k] - o[k]) / d[k], c = (b.max[k] - o[k]) / d[k];
			if (a > c) std::swap(a, c);
			t0 = std::max(t0, a);
			t1 = std::min(t1, c);
			if (t0 > t1) miss = true;
		}
		if (!miss && t0 > 1e-9) best = std::min(best, t0);
	}
	return best <= max_range ? best : -1.0;
}

bool World::overlaps(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const
{
	for (const auto& b : boxes)
		if ((lo.array() <= b.max.array()).all() && (hi.array() >= b.min.array()).all()) return true;
	for (const auto& pl : planes)
	{
		// The corner furthest against the normal is the deepest one behind the plane.
		Eigen::Vector3d c;
		for (int i = 0; i < 3; ++i) c[i] = pl.normal[i] >= 0 ? lo[i] : hi[i];
		if (pl.normal.dot(c - pl.point) <= 0) return true;
	}
	return false;
}

bool World::occupied(const Eigen::Vector3d& p) const
{
	for (const auto& b : boxes)
		if ((p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all()) return true;
	return false;
}

}  // namespace skidloc::sim
