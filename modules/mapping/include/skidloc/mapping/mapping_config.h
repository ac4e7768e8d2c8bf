#pragma once
// The `mapping:` section of a pipeline config: OctoMap occupancy along the trajectory.

#include <skidloc/io/yaml_section.h>

#include <string>
#include <vector>

namespace skidloc::mapping
{
struct MappingConfig
{
	bool enabled = true;
	double resolution = 0.1;       ///< voxel edge [m], in [0.02, 10]
	double max_range = 30.0;       ///< longer rays clear free space only [m]; < 0: no limit
	double prob_hit = 0.7;         ///< occupancy update of an endpoint, in (0.5, 1)
	double prob_miss = 0.4;        ///< of a voxel crossed by a ray, in (0, 0.5)
	double clamping_min = 0.1192;  ///< probabilities are clamped to [min, max]
	double clamping_max = 0.971;
	double occupancy_threshold = 0.5;        ///< a voxel is occupied above this probability
	double z_min = -1e9, z_max = 1e9;        ///< points outside these world heights are dropped [m]
	int decimation = 1;                      ///< every n-th point of a scan is used
	std::vector<std::string> sensor_labels;  ///< observations used ({}: all range sensors)
	double snapshot_period = 0;  ///< map snapshots every this many seconds of data (0: none)
	double occupancy_box = 2.0;  ///< occupancy.csv: half-size in x, y of the box around B [m]
	double occupancy_z_min = 0.1, occupancy_z_max = 2.0;  ///< its heights above B [m], ±50
	unsigned threads = 2;                                 ///< ray-tracing threads of the insertion
	bool fast_insertion = true;   ///< false: OctoMap's own insertPointCloud (for comparison)
	std::size_t queue_size = 64;  ///< scans waiting for the mapping thread, or for the trajectory
	std::size_t max_memory_mb = 512;  ///< the tree stops growing here: later scans are skipped

	/** Reads and validates the keys of `y` (all optional). */
	static MappingConfig fromYaml(io::YamlSection& y);
};
}  // namespace skidloc::mapping
