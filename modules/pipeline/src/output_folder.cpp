#include <skidloc/pipeline/output_folder.h>

#include <filesystem>
#include <stdexcept>

#include <sys/stat.h>

namespace skidloc::pipeline
{
namespace
{
namespace fs = std::filesystem;

constexpr const char* kOutputFiles[] = {"trajectory.tum", "states.csv", "estimates.rawlog",
                                        "alerts.jsonl",   "map.ot",     "map.bt",
                                        "occupancy.csv"};
}  // namespace

std::string prepareOutputFolder(const std::string& dir)
{
	std::error_code ec;
	fs::create_directories(dir, ec);
	if (!fs::is_directory(dir))
		throw std::runtime_error("cannot create output folder '" + dir + "'");
	return dir;
}

EarlierOutputs::EarlierOutputs(std::string dir) : dir_(std::move(dir)), before_(identities(dir_)) {}

std::vector<EarlierOutputs::Identity> EarlierOutputs::identities(const std::string& dir)
{
	std::vector<Identity> ids;
	for (const char* f : kOutputFiles)
	{
		struct stat st;
		if (::stat((fs::path(dir) / f).c_str(), &st) != 0)
			ids.emplace_back();
		else
			ids.emplace_back(std::pair{st.st_dev, st.st_ino});
	}
	return ids;
}

std::vector<std::string> EarlierOutputs::notRewritten() const
{
	std::vector<std::string> w;
	const auto after = identities(dir_);
	for (std::size_t i = 0; i < after.size(); ++i)
		if (after[i] && after[i] == before_[i])
			w.push_back((fs::path(dir_) / kOutputFiles[i]).string() +
			            " is an earlier run's: this run did not write it (its pipeline has no "
			            "stage for it, or --no-map)");
	return w;
}

}  // namespace skidloc::pipeline
