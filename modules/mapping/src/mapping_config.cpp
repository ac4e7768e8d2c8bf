#include <skidloc/mapping/mapping_config.h>

namespace skidloc::mapping
{
MappingConfig MappingConfig::fromYaml(io::YamlSection& y)
{
	using S = io::YamlSection;
	MappingConfig c;
	c.enabled = y.boolean("enabled", c.enabled);
	c.resolution = y.number("resolution", c.resolution, S::between(1e-3, 100));
	c.max_range = y.number("max_range", c.max_range, {});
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
	c.z_min = y.number("z_min", c.z_min, {});
	c.z_max = y.number("z_max", c.z_max,
	                   [&](double v) { return v > c.z_min ? "" : "must be above z_min"; });
	c.decimation = static_cast<int>(y.integer("decimation", c.decimation, S::between(1, 1e6)));
	if (y.has("sensor_labels"))
	{
		const auto n = y.node("sensor_labels");
		if (!n.isSequence()) y.fail("sensor_labels", "expected a list of sensor labels");
		for (const auto& l : n.asSequence()) c.sensor_labels.push_back(l.as<std::string>());
	}
	c.snapshot_period = y.number("snapshot_period", c.snapshot_period, S::nonNegative());
	c.occupancy_box = y.number("occupancy_box", c.occupancy_box, S::positive());
	c.occupancy_z_min = y.number("occupancy_z_min", c.occupancy_z_min, {});
	c.occupancy_z_max = y.number(
	    "occupancy_z_max", c.occupancy_z_max,
	    [&](double v) { return v > c.occupancy_z_min ? "" : "must be above occupancy_z_min"; });
	c.threads = static_cast<unsigned>(y.integer("threads", c.threads, S::between(1, 64)));
	c.fast_insertion = y.boolean("fast_insertion", c.fast_insertion);
	c.queue_size =
	    static_cast<std::size_t>(y.integer("queue_size", long(c.queue_size), S::between(1, 1e6)));
	y.rejectUnknownKeys();
	return c;
}
}  // namespace skidloc::mapping
