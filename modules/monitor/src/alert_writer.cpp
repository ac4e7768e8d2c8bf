#include <skidloc/io/errors.h>
#include <skidloc/monitor/alert_writer.h>

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace skidloc::monitor
{
AlertWriter::AlertWriter(const std::string& path) : out_(path) {}

std::string AlertWriter::toJson(const SlideEvent& e, bool started)
{
	nlohmann::ordered_json j;
	j["event"] = started ? "start" : "end";
	j["cause"] = toString(e.cause);
	j["kind"] = toString(kindOf(e.cause));
	j["severity"] = toString(e.severity);
	j["start"] = e.start;
	j["raised"] = e.raised;
	if (!started)
	{
		j["end"] = e.end;
		j["peak_S"] = e.peak_S;
		j["peak_residual"] = e.peak_residual;
		j["max_slip"] = e.max_slip;
		if (e.cause == SlideCause::stability_margin) j["min_margin"] = e.min_margin;
	}
	j["position"] = {{"x", e.x}, {"y", e.y}};
	return j.dump();
}

void AlertWriter::write(const SlideEvent& e, bool started)
{
	out_.stream() << toJson(e, started) << '\n';
	out_.stream().flush();
	if (!out_.stream()) throw io::OutputError("error writing '" + out_.path() + "'");
}
}  // namespace skidloc::monitor
