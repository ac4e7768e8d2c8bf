#include "run_report.h"

#include <iostream>
#include <stdexcept>

namespace skidloc::app
{
void reportErrorOrWarnings(const pipeline::RunResult& res)
{
	if (!res.error.empty()) throw std::runtime_error(res.error);
	if (res.summary.contains("warnings"))
		for (const auto& w : res.summary["warnings"])
			std::cerr << "skidloc: warning: " << w.get<std::string>() << "\n";
}

void reportRun(const std::string& tag, const pipeline::RunResult& res, const std::string& out)
{
	// What the run's stages reported: a `pipeline:` list may leave some out.
	const auto& s = res.summary;
	const auto part = [&](const char* key, const std::string& what) -> std::string
	{ return s.contains(key) ? ", " + s[key].dump() + what : std::string(); };
	std::string line = part("poses_written", " poses") + part("skipped_total", " samples skipped") +
	                   part("alerts", " slide alerts");
	if (s.contains("mapping"))
		line += ", " + s["mapping"]["observations_inserted"].dump() + " scans mapped";
	std::cerr << "[" << tag << "] " << (line.empty() ? "done" : line.substr(2))
	          << (res.interrupted ? " (interrupted)" : "") << "; outputs in " << out << "/\n";
}
}  // namespace skidloc::app
