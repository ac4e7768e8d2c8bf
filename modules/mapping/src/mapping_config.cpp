#include <skidloc/mapping/mapping_config.h>

namespace skidloc::mapping
{
MappingConfig MappingConfig::fromYaml(io::YamlSection& y)
{
	using S = io::YamlSection;
	MappingConfig c;
	c.enabled = y.boolean("enabled", c.enabled);
	// Bounded work and memory for any accepted value: a ray crosses at most max_range /
	// resolution voxels, and the tree stops growing at max_memory_mb.
	c.resolution = y.number("resolution", c.resolution, S::between(0.02, 10));
	c.max_range = y.number("max_range", c.max_range,
	                       [&](double v)
	                       {
		                       return v < 0 || (v > 0 && v <= 1000 && v / c.resolution <= 5000)
		                                  ? ""
		                                  : "must be < 0 (no limit) or in (0, 1000] and at most "
		                                    "5000 voxels (resolution)";
	                       });
	c.prob_hit = y.number("prob_hit", c.prob_hit,
	                      [](double v) { return v > 0.5 && v < 1 ? "" : "must be in (0.5, 1)"; });
	c.prob_miss = y.number("prob_miss", c.prob_miss,
	                       [](double v) { return v > 0 && v < 0.5 ? "" : "must be in (0, 0.5)"; });
	c.clamping_min =
	    y.number("clamping_min", c.clamping_min,
	             [](double v) { return v > 0 && v < 0.5 ? "" : "must be in (0, 0.5)"; });
	c.clamping_max =
	    y.number("clamping_max", c.clamping_max,
	             [](double v) { return v > 0.5 && v < 1 ? "" : "must be in (0.5, 1)"; });
	c.occupancy_threshold =
	    y.number("occupancy_threshold", c.occupancy_threshold,
	             [&](double v)
	             {
		             return v > c.clamping_min && v < c.clamping_max
		                        ? ""
		                        : "must lie between clamping_min and clamping_max";
	             });
	c.z_min = y.number("z_min", c.z_min, S::between(-1e9, 1e9));
	c.z_max = y.number("z_max", c.z_max,
	                   [&](double v)
	                   { return v > c.z_min && v <= 1e9 ? "" : "must be above z_min, <= 1e9"; });
	c.decimation = static_cast<int>(y.integer("decimation", c.decimation, S::between(1, 1e6)));
	if (y.has("sensor_labels"))
	{
		c.sensor_labels = y.strings("sensor_labels");
	}
	c.snapshot_period = y.number("snapshot_period", c.snapshot_period, S::nonNegative());
	c.occupancy_box =
	    y.number("occupancy_box", c.occupancy_box,
	             [](double v) { return v > 0 && v <= 50 ? "" : "must be in (0, 50]"; });
	c.occupancy_z_min = y.number("occupancy_z_min", c.occupancy_z_min, S::between(-50, 50));
	c.occupancy_z_max = y.number(
	    "occupancy_z_max", c.occupancy_z_max,
	    [&](double v)
	    { return v > c.occupancy_z_min && v <= 50 ? "" : "must be above occupancy_z_min, <= 50"; });
	c.threads = static_cast<unsigned>(y.integer("threads", c.threads, S::between(1, 64)));
	c.fast_insertion = y.boolean("fast_insertion", c.fast_insertion);
	c.max_memory_mb = static_cast<std::size_t>(
	    y.integer("max_memory_mb", long(c.max_memory_mb), S::between(1, 65536)));
	c.queue_size =
	    static_cast<std::size_t>(y.integer("queue_size", long(c.queue_size), S::between(1, 1e6)));
	y.rejectUnknownKeys();
	return c;
}
}  // namespace skidloc::mapping
