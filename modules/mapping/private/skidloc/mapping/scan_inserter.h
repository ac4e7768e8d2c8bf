#pragma once
// Inserting one range scan into an octomap::OcTree, fast. The result is the same map that
// OcTree::insertPointCloud() builds from the same scan, voxel for voxel:
//  - the same voxels: rays are traced by OctoMap's computeRayKeys() algorithm with its exact
//    arithmetic (the tests compare with OctoMap itself), endpoints are occupied, voxels crossed by
//    a ray and by no endpoint are free, one update per voxel per scan, maximum-range rays clear
//    free space only (OctoMap's rules);
//  - the same update per voxel: updateNodeLogOdds() with the tree's hit/miss log-odds and
//    clamping, pruned nodes expanded only when an update changes them.
// What differs is the cost. Rays are traced on several threads into one shared bitmap over
// the scan's bounding box, each voxel looked up as the ray reaches it (the voxels near the
// sensor, which every ray crosses, are found in it instead of a std::unordered_set), and the unique
// voxels are applied in Morton order by one descent of the tree instead of one root-to-leaf search
// per voxel. Inner nodes are kept up to date and pruned on the way back up, as insertPointCloud()
// without lazy evaluation does, so the tree is byte-identical to OctoMap's and saturated free
// space, pruned, is skipped by the next scan's descent.
//
// Internal to modules/mapping: the only skidloc header besides the mapper's sources that
// includes OctoMap; tests and benchmarks of this module use it directly.

#include <octomap/OcTree.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace skidloc::mapping
{
class ScanInserter
{
public:
	/** `threads` ray-tracing threads (1 = none started). */
	explicit ScanInserter(unsigned threads = 2);

	struct Stats
	{
		std::size_t rays = 0;             ///< points traced (NaN and out-of-tree ones excluded)
		std::size_t max_range_rays = 0;   ///< beyond max_range: free space only
		std::size_t free_voxels = 0;      ///< unique voxels updated as free
		std::size_t occupied_voxels = 0;  ///< unique voxels updated as occupied
	};

	/** Inserts `scan` (world frame) seen from `origin`; max_range < 0: no limit. Non-finite
	 *  points must have been removed by the caller. */
	Stats insert(octomap::OcTree& tree, const octomap::Pointcloud& scan,
	             const octomap::point3d& origin, double max_range);

private:
	/** A voxel to update: its Morton code shifted left by one, bit 0 set when occupied. */
	using Code = std::uint64_t;

	struct Window  // the scan's bounding box in keys, for the bitmap
	{
		int x0 = 0, y0 = 0, z0 = 0, nx = 0, ny = 0, nz = 0;
		std::size_t cells() const { return std::size_t(nx) * ny * nz; }
		bool contains(const octomap::OcTreeKey& k) const
		{
			return k[0] >= x0 && k[0] < x0 + nx && k[1] >= y0 && k[1] < y0 + ny && k[2] >= z0 &&
			       k[2] < z0 + nz;
		}
		std::size_t index(const octomap::OcTreeKey& k) const
		{
			return (std::size_t(k[2] - z0) * ny + (k[1] - y0)) * nx + (k[0] - x0);
		}
	};

	void trace(const octomap::OcTree& tree, const octomap::point3d& origin, std::size_t begin,
	           std::size_t end, unsigned worker);
	/** Marks the voxel found; true if this call found it first. */
	bool firstVisit(const octomap::OcTreeKey& k, unsigned worker);
	/** The scan's ray ends (clipped at max_range: no hit) into ends_ and hit_, and the window
	 *  of keys they and the origin `ko` span (padded) into window_. */
	void collectRays(const octomap::OcTree& tree, const octomap::Pointcloud& scan,
	                 const octomap::point3d& origin, const octomap::OcTreeKey& ko, double max_range,
	                 Stats& st);
	void prepareBitmap();
	void clearBitmap();

	unsigned threads_;
	Window window_;
	bool use_bitmap_ = false;
	std::unique_ptr<std::atomic<std::uint64_t>[]> bitmap_;
	std::size_t bitmap_words_ = 0;
	std::vector<octomap::point3d> ends_;  ///< ray ends (clipped to max_range)
	std::vector<std::uint8_t> hit_;       ///< 1: the end is an occupied endpoint
	/** What one tracing thread writes, on cache lines of its own: the ray's end pointer and
	 *  the lists' sizes change at every voxel, and shared lines would bounce between cores. */
	struct alignas(64) Worker
	{
		std::vector<Code> found;           ///< voxels it found first
		std::vector<std::size_t> touched;  ///< bitmap words it set first
	};
	/** OcTreeBaseImpl::computeRayKeys(), step for step, each voxel visited as it is reached. */
	void traceRay(const octomap::OcTree& tree, const octomap::point3d& origin,
	              const octomap::point3d& end, Worker& w);
	std::vector<Worker> workers_;
	std::vector<Code> all_, scratch_;
};

/** Morton code of an OctoMap key: the child index of OcTree's depth d in bits 3(15−d)..+2. */
std::uint64_t mortonCode(const octomap::OcTreeKey& k);

}  // namespace skidloc::mapping
