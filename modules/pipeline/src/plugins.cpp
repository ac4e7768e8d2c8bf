#include <skidloc/io/errors.h>
#include <skidloc/mrpt/register.h>
#include <skidloc/pipeline/plugins.h>

#include <mrpt/system/os.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace skidloc::pipeline
{
void loadPlugins(const std::vector<std::string>& libraries)
{
	registerAllClasses_skidloc_mrpt();
	for (const auto& lib : libraries)
	{
		if (!std::filesystem::exists(lib))
			throw std::runtime_error("plugin '" + lib + "': file not found");
		std::string err;
		if (!mrpt::system::loadPluginModule(lib, err))
			throw std::runtime_error("plugin '" + lib + "': cannot load: " + io::oneLine(err));
	}
}

std::vector<std::string> splitList(const std::string& s)
{
	std::vector<std::string> out;
	std::stringstream ss(s);
	for (std::string part; std::getline(ss, part, ',');)
		if (!part.empty()) out.push_back(part);
	return out;
}

}  // namespace skidloc::pipeline
