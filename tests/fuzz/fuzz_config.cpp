// libFuzzer target: a robot config as YAML text, parsed strictly and validated. Every input
// must give a RobotConfig or a ConfigError / InputError; anything else (another exception, a
// crash, a sanitizer report) is a finding.

#include "fuzz_input.h"

#include <skidloc/io/errors.h>
#include <skidloc/io/robot_config.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	const std::string file = skidloc::fuzz::writeInput(data, size, ".yaml");
	try
	{
		skidloc::io::RobotConfig::load(file);
	}
	catch (const skidloc::io::ConfigError&)
	{
	}
	catch (const skidloc::io::InputError&)
	{
	}
	return 0;
}
