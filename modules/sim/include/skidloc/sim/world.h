#pragma once
// The 3-D world the simulated LiDAR sees: infinite planes and axis-aligned boxes.

#include <Eigen/Core>
#include <vector>

namespace skidloc::sim
{
struct Plane
{
	Eigen::Vector3d point = Eigen::Vector3d::Zero();
	Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct Box
{
	Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Ones();  ///< [m]
};

struct World
{
	std::vector<Plane> planes;
	std::vector<Box> boxes;

	/** Distance along the unit ray to the nearest surface within (0, max_range], or a
	 *  negative value when nothing is hit. */
	double raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
	               double max_range) const;
	/** True if p lies inside or on the surface of any box (for map evaluation). */
	bool occupied(const Eigen::Vector3d& p) const;
	/** True if the closed axis-aligned box [lo, hi] overlaps a box or lies partly behind a
	 *  plane (the ground's solid side), for comparing maps with the world. */
	bool overlaps(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
};

}  // namespace skidloc::sim
