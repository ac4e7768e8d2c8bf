#pragma once
// The DDS subcommands: `play`, `live`, `echo`; and the DDS options `replay --dds` shares.

#include <skidloc/dds/dds_options.h>

#include <mrpt/containers/yaml.h>
#include <CLI/CLI.hpp>

#include <string>

namespace skidloc::app
{
/** --dds-profile, --domain, --robot-id: overrides of the config's `dds:` section. */
struct DdsArgs
{
	std::string profile, robot_id;
	int domain = -1;
	void addOptions(CLI::App* cmd);
	/** The `dds:` section of a pipeline config (a null node: none) with these overrides. */
	dds::DdsOptions resolve(const mrpt::containers::yaml& section, const std::string& file) const;
};

void addPlayCommand(CLI::App& app);
void addLiveCommand(CLI::App& app);
void addEchoCommand(CLI::App& app);
}  // namespace skidloc::app
