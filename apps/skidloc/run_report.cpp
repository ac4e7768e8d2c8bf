#include "run_report.h"

#include <iostream>
#include <stdexcept>

namespace skidloc::app
{
void reportErrorOrWarnings(const pipeline::ReplayResult& res)
{
	if (!res.error.empty()) throw std::runtime_error(res.error);
	if (res.summary.contains("warnings"))
		for (const auto& w : res.summary["warnings"])
			std::cerr << "skidloc: warning: " << w.get<std::string>() << "\n";
}

void reportRun(const std::string& tag, const pipeline::ReplayResult& res, const std::string& out)
{
	const auto& s = res.summary;
	std::cerr << "[" << tag << "] " << s["poses_written"] << " poses, " << s["skipped_total"]
	          << " samples skipped, " << s["alerts"] << " slide alerts"
	          << (s.contains("mapping")
	                  ? ", " + s["mapping"]["observations_inserted"].dump() + " scans mapped"
	                  : std::string())
	          << (res.interrupted ? " (interrupted)" : "") << "; outputs in " << out << "/\n";
}
}  // namespace skidloc::app
