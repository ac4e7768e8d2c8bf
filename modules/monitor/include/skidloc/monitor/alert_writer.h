#pragma once
// alerts.jsonl: one JSON object per line, a line when an event starts and one when it ends,
// each flushed at once so that a crash loses nothing already reported.

#include <skidloc/monitor/slide_monitor.h>

#include <fstream>
#include <string>

namespace skidloc::monitor
{
class AlertWriter
{
public:
	/** Throws std::runtime_error naming the file when it cannot be written. */
	explicit AlertWriter(const std::string& path);
	void write(const SlideEvent& e, bool started);
	static std::string toJson(const SlideEvent& e, bool started);

private:
	std::string path_;
	std::ofstream out_;
};
}  // namespace skidloc::monitor
