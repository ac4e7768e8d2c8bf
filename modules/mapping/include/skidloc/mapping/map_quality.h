#pragma once
// How well a map written by OccupancyMapper matches the true world of a simulation.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace skidloc::mapping
{
/** The quality of a map against the true world (simulated data). */
struct MapQuality
{
	std::size_t occupied = 0;        ///< occupied voxels (at the map's resolution)
	std::size_t true_positive = 0;   ///< occupied voxels within `tolerance` of an obstacle
	std::size_t solid = 0;           ///< observed voxels (free or occupied) inside an obstacle
	std::size_t solid_occupied = 0;  ///< ... of them occupied
	double precision = 0;            ///< true_positive / occupied
	double recall = 0;               ///< solid_occupied / solid
	double resolution = 0, tolerance = 0;
};

/** Compares the occupied voxels of `map_file` (.bt or .ot) with the true world, given as a
 *  test "does the closed box [lo, hi] overlap an obstacle". Precision counts an occupied voxel
 *  right when it lies within `tolerance` of an obstacle (< 0: half a voxel, for range noise
 *  that puts surface points on either side of a face); recall is over the observed voxels
 *  whose interior lies in an obstacle. Throws std::runtime_error naming an unreadable file. */
MapQuality evaluateMap(
    const std::string& map_file,
    const std::function<bool(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)>& overlaps,
    double tolerance = -1);

}  // namespace skidloc::mapping
