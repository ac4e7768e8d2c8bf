#pragma once
// The top-level YAML of a run (config/skidloc.yaml): robot, estimator and plugins.

#include <skidloc/io/robot_config.h>
#include <skidloc/pipeline/encoder_speed.h>

#include <mrpt/containers/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** One entry of `pipeline:` or `stages:`: a registered stage class
 *  (skidloc::ConfigurableStage) and its params. */
struct StageConfig
{
	std::string class_name;
	mrpt::containers::yaml params = mrpt::containers::yaml::Map();
	bool has_params = false;  ///< `params:` was given (possibly empty)
	std::string path;         ///< "stages[i]", "pipeline[i]", for errors
	/** `plugin:`, the library that registers the class (relative: to the config's folder);
	 *  also appended to PipelineConfig::plugins, which are loaded before the run. */
	std::string plugin;
};

struct PipelineConfig
{
	std::string file;  ///< where it was loaded from ("" for built-in defaults)
	io::RobotConfig robot;
	std::string estimator_class = "skidloc::WheelOdometry";
	mrpt::containers::yaml estimator_params = mrpt::containers::yaml::Map();
	std::vector<std::string> plugins;  ///< shared libraries to load before creating classes
	std::optional<int> scheme;         ///< `scheme:` for the SlipAwareEKF family (1, 2, 3)
	double reorder_window = 0.05;      ///< samples are put in time order within this [s]
	double live_reorder_window = 0.0;  ///< the same in live mode (latency: 0 = none) [s]
	double max_time_jump = 60.0;       ///< a timestamp this far from the stream's is skipped [s]
	std::string fallback_estimator = "skidloc::WheelOdometry";  ///< when there is no IMU
	EncoderSpeed::Parameters wheel_speeds;  ///< `wheel_speeds:`: speeds from encoder ticks
	mrpt::containers::yaml monitor = mrpt::containers::yaml::Map();  ///< SlideMonitor params
	/** `mapping:`, the occupancy map stage's parameters (skidloc::OccupancyMapStage reads
	 *  them: mapping::MappingConfig). */
	mrpt::containers::yaml mapping = mrpt::containers::yaml::Map();
	mrpt::containers::yaml dds;  ///< `dds:` (read by the DDS commands); null if absent
	/** `source:`, where `skidloc run`'s data comes from: {class_name, plugin, params}, e.g.
	 *  skidloc::RawlogSource with params {path: X.rawlog} (configurable_source.h). `replay`
	 *  and `live` make theirs from their flags instead. */
	std::optional<StageConfig> source;
	/** `pipeline:`, the run's own stages in order; absent: defaultPipeline(). */
	std::optional<std::vector<StageConfig>> pipeline;
	/** `stages:`, fed every estimate and alert after the pipeline's (and code's), in order. */
	std::vector<StageConfig> stages;

	/** `pipeline:`, or the default list when absent: builtinStages(), in that order. */
	std::vector<StageConfig> pipelineStages() const;
	/** The built-in stages, the default `pipeline:`: skidloc::SlideMonitorStage,
	 *  skidloc::EstimateFilesStage, skidloc::AlertFileStage, skidloc::OccupancyMapStage. */
	static const std::vector<std::string>& builtinStages();
	/** Whether the run's own stages include `class_name`. */
	bool runs(const std::string& class_name) const;

	/** Loads and validates `file`. `robot:` is a path (relative to the file) or an inline
	 *  map; `estimator:` is a class name or {class_name, params}. */
	static PipelineConfig load(const std::string& file);
	/** load(file), or the default config (config/skidloc.yaml) when `file` is empty. */
	static PipelineConfig loadOrDefault(const std::string& file);

	/** Command-line overrides: another estimator class (which then starts from its own
	 *  defaults: the config's params belong to the config's class) and a scheme. */
	void overrideEstimator(const std::string& cls, std::optional<int> scheme_override);
};

/** config/skidloc.yaml of the data folder (io::findDataFile: $SKIDLOC_DATA_DIR, the installed
 *  share/skidloc or the source tree). */
std::string defaultConfigPath();

}  // namespace skidloc::pipeline
