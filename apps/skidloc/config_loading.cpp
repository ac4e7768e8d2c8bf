#include "config_loading.h"

#include "dds_commands.h"

#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/mapping/mapping_config.h>
#include <skidloc/pipeline/plugins.h>

#include <algorithm>

namespace skidloc::app
{
pipeline::PipelineConfig loadPipelineConfig(const std::string& file)
{
	auto c = pipeline::PipelineConfig::loadOrDefault(file);
	DdsArgs().resolve(c.dds, c.file);  // validates `dds:`
	// and `mapping:`, which the occupancy map stage reads when a run starts: its keys are
	// checked for every command, mapping or not.
	io::YamlSection m(c.mapping, c.file, "mapping");
	mapping::MappingConfig::fromYaml(m);
	pipeline::loadPlugins(c.plugins);
	const auto known = estimation::registeredEstimators();
	const auto check = [&](const std::string& key, const std::string& cls)
	{
		if (std::find(known.begin(), known.end(), cls) != known.end()) return;
		std::string all;
		for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
		throw io::ConfigError(c.file + ": key '" + key + "': '" + cls +
		                      "' is not a registered estimator (registered: " + all +
		                      "; load others with plugins: or --plugins)");
	};
	check("estimator.class_name", c.estimator_class);
	check("fallback_estimator", c.fallback_estimator);
	return c;
}
}  // namespace skidloc::app
