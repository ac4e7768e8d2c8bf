#pragma once
// The robot a command works with: --robot FILE, else the robot of --config (pipeline YAML),
// else the default config/skidloc.yaml.

#include <skidloc/io/robot_config.h>

#include <CLI/CLI.hpp>
#include <string>

namespace skidloc::app
{
struct RobotChoice
{
	std::string config, robot;
	void addOptions(CLI::App* cmd);
	io::RobotConfig load() const;
};
}  // namespace skidloc::app
