#include <skidloc/eval/slide_scoring.h>
#include <skidloc/io/errors.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>
#include <map>

namespace skidloc::eval
{
std::string kindOfCause(const std::string& cause)
{
	if (cause == "slip") return "wheel_slip";
	if (cause == "stability_margin") return "stability_warning";
	return "slide";
}

const std::vector<std::string>& alertKinds()
{
	static const std::vector<std::string> k = {"slide", "stability_warning", "wheel_slip"};
	return k;
}

namespace
{
std::vector<Interval> readIntervals(const std::string& path, const char* key, bool required)
{
	std::ifstream f(path);
	if (!f) throw io::InputError(path + ": cannot open slides file");
	try
	{
		const auto j = nlohmann::json::parse(f);
		std::vector<Interval> out;
		if (!required && !j.contains(key)) return out;
		for (const auto& i : j.at(key))
			out.push_back({i.at("start").get<double>(), i.at("end").get<double>(),
			               i.value("reason", std::string("slide")), ""});
		return out;
	}
	catch (const std::exception& e)
	{
		throw io::InputError(path + ": not a slides file (" + io::oneLine(e) + ")");
	}
}
}  // namespace

std::vector<Interval> readSlides(const std::string& path)
{
	return readIntervals(path, "intervals", true);
}

std::vector<Interval> readSkipped(const std::string& path)
{
	return readIntervals(path, "skipped", false);
}

std::vector<Interval> readAlerts(const std::string& path)
{
	std::ifstream f(path);
	if (!f) throw io::InputError(path + ": cannot open alerts file");
	std::vector<Interval> out;
	std::map<std::pair<std::string, double>, bool> open;  // (cause, start) → ended
	std::string line;
	for (int n = 1; std::getline(f, line); ++n)
	{
		if (line.empty()) continue;
		try
		{
			const auto j = nlohmann::json::parse(line);
			const std::string ev = j.at("event"), cause = j.at("cause");
			const double start = j.at("start");
			const std::string kind = j.value("kind", kindOfCause(cause));
			const double raised = j.value("raised", std::numeric_limits<double>::quiet_NaN());
			if (ev == "start")
				open.emplace(std::make_pair(cause, start), false);
			else
			{
				out.push_back({start, j.at("end").get<double>(), cause, kind, raised});
				open[{cause, start}] = true;
			}
		}
		catch (const std::exception& e)
		{
			throw io::InputError(path + ": line " + std::to_string(n) + ": " + io::oneLine(e));
		}
	}
	for (const auto& [k, ended] : open)
		if (!ended)  // cut off: a crash, say
			out.push_back({k.second, k.second, k.first, kindOfCause(k.first)});
	return out;
}

namespace
{
bool overlap(const Interval& a, const Interval& b)
{
	return a.start <= b.end && b.start <= a.end;
}
}  // namespace

SlideScore scoreSlidesOfKind(const std::vector<Interval>& truth,
                             const std::vector<Interval>& alerts, const std::string& kind,
                             double duration, const std::vector<Interval>& skipped)
{
	std::vector<Interval> some;
	for (const auto& a : alerts)
		if (a.kind == kind) some.push_back(a);
	return scoreSlides(truth, some, duration, skipped);
}

SlideScore scoreSlides(const std::vector<Interval>& truth, const std::vector<Interval>& given,
                       double duration, const std::vector<Interval>& skipped)
{
	SlideScore s;
	s.true_slides = truth.size();
	// Every event counts: a stability-margin warning that comes before a slide and lasts into
	// it has detected it (early). Where the truth is not known (a skipped stretch of a
	// labeller's reference) an alert is neither right nor wrong.
	std::vector<Interval> alerts;
	for (const auto& a : given)
	{
		bool inside = false;
		for (const auto& k : skipped) inside = inside || (a.start >= k.start && a.end <= k.end);
		if (!inside) alerts.push_back(a);
	}
	const std::vector<Interval>& all = alerts;
	std::vector<Interval> warnings;
	for (const auto& a : all)
		if (a.cause == "stability_margin") warnings.push_back(a);
	s.alerts = alerts.size();
	s.warnings = warnings.size();
	for (const auto& t : truth)
	{
		// The first alert raised that overlaps the slide; its latency from when it was raised
		// (a CUSUM's alert starts at its estimated onset, before it was raised).
		const Interval* first = nullptr;
		for (const auto& a : alerts)
			if (overlap(a, t) && (!first || a.raisedAt() < first->raisedAt())) first = &a;
		if (first) ++s.detected, s.latencies.push_back(first->raisedAt() - t.start);
	}
	double sliding = 0;
	for (const auto& t : truth) sliding += t.end - t.start;
	for (const auto& a : alerts)
	{
		bool m = false;
		for (const auto& t : truth) m = m || overlap(a, t);
		s.matched_alerts += m;
	}
	for (const auto& w : warnings)
		for (const auto& t : truth)
			if (overlap(w, t) || (w.start <= t.start && t.start - w.end < 1.0))
			{
				++s.warnings_before_or_during_slides;
				break;
			}
	if (s.alerts) s.precision = double(s.matched_alerts) / s.alerts;
	if (s.true_slides) s.recall = double(s.detected) / s.true_slides;
	s.latency = ErrorStats::of(s.latencies);
	if (!s.latencies.empty())  // median of signed latencies (ErrorStats is for magnitudes)
	{
		auto v = s.latencies;
		std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
		s.latency.median = v[v.size() / 2];
	}
	double unknown = 0;
	for (const auto& k : skipped) unknown += k.end - k.start;
	const double quiet_minutes = std::max(duration - sliding - unknown, 1e-9) / 60.0;
	s.false_alarms_per_minute = double(s.alerts - s.matched_alerts) / quiet_minutes;
	return s;
}
}  // namespace skidloc::eval
