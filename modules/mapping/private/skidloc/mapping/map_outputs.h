#pragma once
// What the occupancy mapper writes besides the tree itself: the map files (map.bt, map.ot,
// snapshots), the lines of occupancy.csv, the tree's part of summary.json, and its counts of
// range observations not inserted.

#include <skidloc/mapping/mapping_config.h>
#include <skidloc/mapping/occupancy_mapper.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <memory>
#include <string>

namespace octomap
{
class OcTree;
}
namespace skidloc::io
{
class AtomicFile;
}

namespace skidloc::mapping
{
/** Range observations not inserted, by cause. Each thread has its own (the pipeline's and the
 *  mapping thread's), added up once the mapping thread has ended: no counter is shared. */
struct SkipCounts
{
	std::size_t other_sensor_label = 0, no_timestamp = 0, outside_trajectory = 0, interrupted = 0,
	            dropped_behind = 0, bad_sensor_pose = 0, outside_tree = 0, map_memory_limit = 0;

	SkipCounts& operator+=(const SkipCounts& o)
	{
		other_sensor_label += o.other_sensor_label, no_timestamp += o.no_timestamp;
		outside_trajectory += o.outside_trajectory, interrupted += o.interrupted;
		dropped_behind += o.dropped_behind, bad_sensor_pose += o.bad_sensor_pose;
		outside_tree += o.outside_tree, map_memory_limit += o.map_memory_limit;
		return *this;
	}
	/** (summary.json key, count, warning text or null), in the key order of summary.json. */
	template <class F>
	void forEach(F&& f) const
	{
		f("bad_sensor_pose", bad_sensor_pose, "range observations with a non-finite sensor pose");
		f("dropped_behind", dropped_behind,
		  "range observations dropped: the mapping thread was behind");
		f("interrupted", interrupted, nullptr);
		f("map_memory_limit", map_memory_limit,
		  "range observations: the map reached mapping.max_memory_mb");
		f("no_timestamp", no_timestamp, "range observations without a timestamp");
		f("other_sensor_label", other_sensor_label, nullptr);
		f("outside_trajectory", outside_trajectory,
		  "range observations outside the trajectory's time span");
		f("outside_tree", outside_tree,
		  "range observations whose sensor lies outside the map's extent");
	}
};

/** map.bt (maximum likelihood) or map.ot (full probabilities), under a temporary name. */
std::unique_ptr<io::AtomicFile> writeTree(const octomap::OcTree& tree, const std::string& path);

/** `line` = occupancy.csv's line for the robot at `p` after inserting `points` points: time,
 *  position, points, the occupied voxels in the box of mapping.occupancy_* around it and the
 *  distance to the nearest one (empty when none). */
void appendOccupancyLine(const octomap::OcTree& tree, const MappingConfig& cfg,
                         const StampedPose& p, std::size_t points, std::string& line);

/** The tree's part of the mapper's summary.json: leaves, voxels and volumes occupied and free,
 *  nodes, memory, bounding box. */
void addTreeSummary(const octomap::OcTree& tree, double resolution, nlohmann::json& s);
}  // namespace skidloc::mapping
