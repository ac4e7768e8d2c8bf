#include "robot_option.h"

#include "config_loading.h"

namespace skidloc::app
{
void RobotChoice::addOptions(CLI::App* cmd)
{
	cmd->add_option("--config", config,
	                "Pipeline YAML whose robot to use (default: config/skidloc.yaml)");
	cmd->add_option("--robot", robot, "Robot YAML (like config/robot.yaml); overrides --config");
}

io::RobotConfig RobotChoice::load() const
{
	if (!robot.empty()) return io::RobotConfig::load(robot);
	return loadPipelineConfig(config).robot;
}
}  // namespace skidloc::app
