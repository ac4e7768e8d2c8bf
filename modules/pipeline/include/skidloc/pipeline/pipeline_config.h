#pragma once
// The top-level YAML of a run (config/skidloc.yaml): robot, estimator and plugins.

#include <skidloc/io/robot_config.h>

#include <mrpt/containers/yaml.h>

#include <string>
#include <vector>

namespace skidloc::pipeline
{
struct PipelineConfig
{
	std::string file;  ///< where it was loaded from ("" for built-in defaults)
	io::RobotConfig robot;
	std::string estimator_class = "skidloc::WheelOdometry";
	mrpt::containers::yaml estimator_params = mrpt::containers::yaml::Map();
	std::vector<std::string> plugins;  ///< shared libraries to load before creating classes

	/** Loads and validates `file`. `robot:` is a path (relative to the file) or an inline
	 *  map; `estimator:` is a class name or {class_name, params}. */
	static PipelineConfig load(const std::string& file);
};

/** The default config shipped in the source tree, config/skidloc.yaml. */
std::string defaultConfigPath();

}  // namespace skidloc::pipeline
