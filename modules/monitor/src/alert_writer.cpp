#include <skidloc/monitor/alert_writer.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace skidloc::monitor
{
AlertWriter::AlertWriter(const std::string& path) : path_(path), out_(path, std::ios::trunc)
{
	if (!out_) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
}

std::string AlertWriter::toJson(const SlideEvent& e, bool started)
{
	nlohmann::ordered_json j;
	j["event"] = started ? "start" : "end";
	j["cause"] = e.cause;
	j["severity"] = e.severity;
	j["start"] = e.start;
	if (!started)
	{
		j["end"] = e.end;
		j["peak_S"] = e.peak_S;
		j["peak_residual"] = e.peak_residual;
		j["max_slip"] = e.max_slip;
		if (e.cause == "stability_margin") j["min_margin"] = e.min_margin;
	}
	j["position"] = {{"x", e.x}, {"y", e.y}};
	return j.dump();
}

void AlertWriter::write(const SlideEvent& e, bool started)
{
	out_ << toJson(e, started) << '\n';
	out_.flush();
	if (!out_) throw std::runtime_error("error writing '" + path_ + "'");
}
}  // namespace skidloc::monitor
