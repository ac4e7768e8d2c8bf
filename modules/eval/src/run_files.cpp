#include <skidloc/eval/run_files.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/rawlog_names.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace skidloc::eval
{
namespace
{
namespace fs = std::filesystem;

std::string ifExists(const fs::path& p)
{
	return fs::exists(p) ? p.string() : std::string();
}

std::string rawlogOf(const fs::path& dir)
{
	const fs::path summary = dir / "summary.json";
	std::ifstream f(summary);
	if (!f) throw io::InputError(dir.string() + ": no summary.json (not a replay output folder)");
	nlohmann::json j;
	try
	{
		j = nlohmann::json::parse(f);
	}
	catch (const std::exception& e)
	{
		throw io::InputError(dir.string() + ": summary.json is not JSON (" + io::oneLine(e) + ")");
	}
	if (!j.contains("rawlog") || !j["rawlog"].is_string())
		throw io::InputError(dir.string() + ": summary.json names no rawlog (not a replay run?)");
	return j["rawlog"].get<std::string>();
}
}  // namespace

RunFiles RunFiles::locate(const std::string& dir_name)
{
	const fs::path dir(dir_name);
	RunFiles r;
	r.dir = dir_name;
	fs::path rawlog(rawlogOf(dir));
	if (rawlog.is_relative() && !fs::exists(rawlog) && fs::exists(dir / rawlog))
		rawlog = dir / rawlog;
	r.rawlog = rawlog.string();
	const std::string base = io::rawlogBase(r.rawlog);  // as skidloc sim names its outputs
	r.gt_tum = ifExists(base + ".gt.tum");
	if (r.gt_tum.empty())
		throw io::InputError(dir_name + ": no ground truth " + base + ".gt.tum beside the rawlog " +
		                     r.rawlog + " that summary.json names");
	r.trajectory = ifExists(dir / "trajectory.tum");
	if (r.trajectory.empty()) throw io::InputError(dir_name + ": no trajectory.tum");
	r.states = ifExists(dir / "states.csv");
	r.alerts = ifExists(dir / "alerts.jsonl");
	r.truth_csv = ifExists(base + ".truth.csv");
	r.slides_json = ifExists(base + ".slides.json");
	return r;
}
}  // namespace skidloc::eval
