#include <skidloc/pipeline/pipeline_config.h>

#include <skidloc/io/data_dir.h>

#include <algorithm>
#include <filesystem>

namespace skidloc::pipeline
{
namespace fs = std::filesystem;

std::string defaultConfigPath()
{
	return io::findDataFile("config/skidloc.yaml");
}

void PipelineConfig::overrideEstimator(const std::string& cls, std::optional<int> scheme_override)
{
	if (!cls.empty() && cls != estimator_class)
	{
		estimator_class = cls;
		estimator_params = mrpt::containers::yaml::Map();
	}
	if (scheme_override) scheme = scheme_override;
}

const std::vector<std::string>& PipelineConfig::builtinStages()
{
	static const std::vector<std::string> names = {
	    "skidloc::SlideMonitorStage", "skidloc::EstimateFilesStage", "skidloc::AlertFileStage",
	    "skidloc::OccupancyMapStage"};
	return names;
}

bool PipelineConfig::runs(const std::string& class_name) const
{
	const auto list = pipelineStages();
	return std::any_of(list.begin(), list.end(),
	                   [&](const StageConfig& s) { return s.class_name == class_name; });
}

std::vector<StageConfig> PipelineConfig::pipelineStages() const
{
	if (pipeline) return *pipeline;
	std::vector<StageConfig> list;
	for (const auto& cls : builtinStages())
	{
		StageConfig sc;
		sc.class_name = cls;
		sc.path = "pipeline[" + std::to_string(list.size()) + "]";
		list.push_back(std::move(sc));
	}
	return list;
}

PipelineConfig PipelineConfig::loadOrDefault(const std::string& file)
{
	return load(file.empty() ? defaultConfigPath() : file);
}

namespace
{
/** `robot:`, a path (relative to the config's folder) or an inline map. */
io::RobotConfig loadRobot(io::YamlSection& root, const std::string& file)
{
	const auto robot_node = root.node("robot");
	if (robot_node.isScalar())
	{
		fs::path p = robot_node.as<std::string>();
		if (p.is_relative()) p = fs::path(file).parent_path() / p;
		return io::RobotConfig::load(p.string());
	}
	io::YamlSection r(robot_node, file, "robot");
	return io::RobotConfig::fromYaml(r);
}

/** The library an entry's `plugin:` names, relative to the config's folder; a file that is
 *  not there is an error naming the key. */
std::string pluginPath(io::YamlSection& entry, const std::string& config_file)
{
	fs::path p = entry.string("plugin");
	if (p.is_relative() && !config_file.empty()) p = fs::path(config_file).parent_path() / p;
	if (!fs::is_regular_file(p)) entry.fail("plugin", "no library at '" + p.string() + "'");
	return p.string();
}

/** `estimator:`, a class name or {class_name, plugin, params}. */
void loadEstimator(const mrpt::containers::yaml& est, const std::string& file, PipelineConfig& c)
{
	if (est.isScalar())
	{
		c.estimator_class = est.as<std::string>();
		return;
	}
	io::YamlSection e(est, file, "estimator");
	c.estimator_class = e.string("class_name");
	if (e.has("plugin")) c.plugins.push_back(pluginPath(e, file));
	if (e.has("params"))
	{
		c.estimator_params = e.node("params");
		if (!c.estimator_params.isMap())
			e.fail("params", "expected a map of the estimator's parameters");
	}
	e.rejectUnknownKeys();
}

/** One {class_name, plugin, params} entry (a stage's or the source's), `path` in errors. */
StageConfig classEntry(io::YamlSection& st, const std::string& path, const std::string& file,
                       const char* what)
{
	StageConfig sc;
	sc.path = path;
	sc.class_name = st.string("class_name");
	if (st.has("plugin")) sc.plugin = pluginPath(st, file);
	if ((sc.has_params = st.has("params")))
	{
		sc.params = st.node("params");
		if (!sc.params.isMap())
			st.fail("params", std::string("expected a map of the ") + what + "'s parameters");
	}
	st.rejectUnknownKeys();
	return sc;
}

/** `pipeline:` or `stages:`: a list of {class_name, params}. */
std::vector<StageConfig> stageList(io::YamlSection& root, const std::string& key)
{
	std::vector<StageConfig> list;
	for (auto& st : root.sections(key))
		list.push_back(
		    classEntry(st, key + "[" + std::to_string(list.size()) + "]", root.file(), "stage"));
	return list;
}
}  // namespace

PipelineConfig PipelineConfig::load(const std::string& file)
{
	PipelineConfig c;
	c.file = file;
	io::YamlSection root(io::YamlSection::parseFile(file), file);

	c.robot = loadRobot(root, file);
	if (root.has("estimator")) loadEstimator(root.node("estimator"), file, c);

	if (root.has("scheme"))
		c.scheme = static_cast<int>(root.integer("scheme", io::YamlSection::between(1, 3)));
	c.reorder_window =
	    root.number("reorder_window", c.reorder_window, io::YamlSection::between(0, 10));
	c.live_reorder_window =
	    root.number("live_reorder_window", c.live_reorder_window, io::YamlSection::between(0, 10));
	c.max_time_jump =
	    root.number("max_time_jump", c.max_time_jump, io::YamlSection::between(0.1, 1e6));
	c.fallback_estimator = root.string("fallback_estimator", c.fallback_estimator);
	if (root.has("wheel_speeds"))
	{
		io::YamlSection w = root.section("wheel_speeds");
		auto& p = c.wheel_speeds;
		p.quantisation_std =
		    w.number("quantisation_std", p.quantisation_std, io::YamlSection::between(1e-5, 1.0));
		p.max_window = w.number("max_window", p.max_window, io::YamlSection::between(0.001, 2.0));
		w.rejectUnknownKeys();
	}
	if (root.has("monitor"))
	{
		c.monitor = root.node("monitor");
		if (!c.monitor.isMap())
			root.fail("monitor", "expected a map of the slide monitor's parameters");
	}
	// Read by the stage that owns it (the occupancy map's, modules/mapping) when the run
	// starts, which names its keys `mapping.*` in its errors.
	if (root.has("mapping"))
	{
		c.mapping = root.node("mapping");
		if (!c.mapping.isMap()) root.fail("mapping", "expected a map of key: value entries");
	}
	if (root.has("dds"))
	{
		c.dds = root.node("dds");
		if (!c.dds.isMap()) root.fail("dds", "expected a map of DDS settings");
	}
	if (root.has("plugins"))
	{
		const auto listed = root.strings("plugins");
		c.plugins.insert(c.plugins.begin(), listed.begin(), listed.end());
	}
	// Classes are checked when the run starts: a plugin may register them.
	if (root.has("source"))
	{
		io::YamlSection src = root.section("source");
		c.source = classEntry(src, "source", file, "source");
	}
	if (root.has("pipeline")) c.pipeline = stageList(root, "pipeline");
	if (root.has("stages")) c.stages = stageList(root, "stages");
	// Each entry's plugin: loaded with the `plugins:` list (each library once).
	const auto addPlugins = [&](const std::vector<StageConfig>& list)
	{
		for (const auto& sc : list)
			if (!sc.plugin.empty() &&
			    std::find(c.plugins.begin(), c.plugins.end(), sc.plugin) == c.plugins.end())
				c.plugins.push_back(sc.plugin);
	};
	if (c.source) addPlugins({*c.source});
	if (c.pipeline) addPlugins(*c.pipeline);
	addPlugins(c.stages);
	root.rejectUnknownKeys();
	return c;
}

}  // namespace skidloc::pipeline
