#include <skidloc/io/data_dir.h>
#include <skidloc/io/errors.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <vector>

namespace skidloc::io
{
namespace fs = std::filesystem;

namespace
{
constexpr const char* kEnv = "SKIDLOC_DATA_DIR";
constexpr const char* kBuildTreeFile = "skidloc_build_tree.txt";  // written by CMake

struct DataDir
{
	fs::path dir;
	std::string how;  ///< which rule of data_dir.h found it, for error messages
};

bool holdsConfig(const fs::path& d)
{
	std::error_code ec;
	return fs::is_directory(d / "config", ec);
}

/** The folders of the running executable and of this library (they differ for a program
 *  linking an installed skidloc from elsewhere), without duplicates. */
std::vector<fs::path> programDirs()
{
	std::vector<fs::path> dirs;
	std::error_code ec;
	const auto exe = fs::read_symlink("/proc/self/exe", ec);
	if (!ec) dirs.push_back(exe.parent_path());
	Dl_info info{};
	if (dladdr(reinterpret_cast<const void*>(&dataDir), &info) && info.dli_fname && *info.dli_fname)
	{
		const auto lib = fs::weakly_canonical(info.dli_fname, ec).parent_path();
		if (!ec && std::find(dirs.begin(), dirs.end(), lib) == dirs.end()) dirs.push_back(lib);
	}
	return dirs;
}

/** The source folder that `build`/skidloc_build_tree.txt names, or empty. */
fs::path sourceTreeOf(const fs::path& build)
{
	std::ifstream f(build / kBuildTreeFile);
	std::string line;
	if (!f || !std::getline(f, line)) return {};
	while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
	return line;
}

DataDir locate()
{
	if (const char* e = std::getenv(kEnv); e && *e)
	{
		if (!holdsConfig(e))
			throw ConfigError(std::string(kEnv) + "=" + e +
			                  ": no config/ folder there (SKIDLOC_DATA_DIR names the folder "
			                  "that holds config/)");
		return {e, std::string("from ") + kEnv};
	}
	const auto dirs = programDirs();
	std::string tried = std::string(kEnv) + " (not set)";
	for (const auto& d : dirs)
	{
		const auto share = d.parent_path() / "share" / "skidloc";
		if (holdsConfig(share)) return {share, "installed beside " + d.string()};
		tried += ", " + share.string();
	}
	for (const auto& d : dirs)
	{
		const auto src = sourceTreeOf(d.parent_path());
		if (!src.empty() && holdsConfig(src))
			return {src, "the source tree of the build folder " + d.parent_path().string()};
		tried += ", " + (d.parent_path() / kBuildTreeFile).string();
	}
	throw ConfigError("no skidloc data folder (one holding config/) found: tried " + tried +
	                  "; set SKIDLOC_DATA_DIR to the folder that holds config/");
}
}  // namespace

fs::path dataDir()
{
	return locate().dir;
}

std::string findDataFile(const std::string& relative)
{
	const auto d = locate();
	const auto file = d.dir / relative;
	std::error_code ec;
	if (!fs::exists(file, ec))
		throw ConfigError(file.string() + ": data file '" + relative + "' not found in " +
		                  d.dir.string() + " (" + d.how +
		                  "); set SKIDLOC_DATA_DIR to the folder that holds config/");
	return file.string();
}
}  // namespace skidloc::io
