#pragma once
// alerts.jsonl: one JSON object per line, a line when an event starts and one when it ends,
// each flushed at once (into the temporary file: a crash loses nothing already reported), and
// renamed into place with the run's other outputs by commit().

#include <skidloc/monitor/slide_monitor.h>

#include <skidloc/io/atomic_file.h>

#include <string>

namespace skidloc::monitor
{
class AlertWriter
{
public:
	/** Throws std::runtime_error naming the file when it cannot be written. */
	explicit AlertWriter(const std::string& path);
	void write(const SlideEvent& e, bool started);
	void commit() { out_.commit(); }
	static std::string toJson(const SlideEvent& e, bool started);

private:
	io::AtomicFile out_;
};
}  // namespace skidloc::monitor
