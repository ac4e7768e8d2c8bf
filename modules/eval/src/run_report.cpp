#include <skidloc/eval/run_report.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace skidloc::eval
{
namespace
{
using nlohmann::ordered_json;
constexpr double kDeg = 180.0 / M_PI;

std::string fmt(const char* f, double v)
{
	if (!std::isfinite(v)) return "–";
	char b[64];
	std::snprintf(b, sizeof(b), f, v);
	return b;
}

ordered_json toJson(const SampleSummary& s)
{
	return {{"n", s.n}, {"median", s.median}, {"p90", s.p90}, {"mean", s.mean}};
}

ordered_json toJson(const NeesStats& s)
{
	return {{"samples", s.samples},
	        {"skipped_not_positive_definite", s.skipped},
	        {"mean", s.mean},
	        {"band", {s.band_low, s.band_high}},
	        {"inside_band", s.inside_band},
	        {"mean_x", s.mean_x},
	        {"mean_y", s.mean_y},
	        {"mean_yaw", s.mean_yaw}};
}

ordered_json runToJson(const RunEvaluation& r)
{
	ordered_json j;
	j["dir"] = r.files.dir;
	j["rawlog"] = r.files.rawlog;
	j["scenario"] = r.scenario.empty() ? ordered_json(nullptr) : ordered_json(r.scenario);
	j["seed"] = r.seed ? ordered_json(*r.seed) : ordered_json(nullptr);
	j["ate_rmse"] = r.trajectory.ate.rmse;
	j["ate_max"] = r.trajectory.ate.max;
	j["rpe_rmse"] = r.trajectory.rpe.rmse;
	j["path_length"] = r.trajectory.path_length;
	j["final_drift_percent"] = r.trajectory.final_drift_percent;
	j["final_yaw_error_deg"] = r.final_yaw_error * kDeg;
	j["max_yaw_error_deg"] = r.max_yaw_error * kDeg;
	j["yaw_source"] = r.yaw_source;
	j["nees"] = r.nees_stats ? toJson(*r.nees_stats) : ordered_json(nullptr);
	j["slides"] = nullptr;
	if (r.slides)
		j["slides"] = {
		    {"true_slides", r.slides->true_slides}, {"detected", r.slides->detected},
		    {"alerts", r.slides->alerts},           {"matched_alerts", r.slides->matched_alerts},
		    {"precision", r.slides->precision},     {"recall", r.slides->recall}};
	return j;
}

ordered_json neesTestToJson(const MultiRunNees& m)
{
	return {{"runs", m.runs},     {"times", m.times},
	        {"mean", m.mean},     {"band", {m.band_low, m.band_high}},
	        {"inside", m.inside}, {"inside_share", m.inside_share}};
}

std::string summaryLine(const char* what, const SampleSummary& s, const char* f)
{
	return std::string("  ") + what + ": " + fmt(f, s.median) + " / " + fmt(f, s.p90) + " / " +
	       fmt(f, s.mean) + " (" + std::to_string(s.n) + " runs)\n";
}
}  // namespace

ordered_json runsToJson(const std::vector<RunEvaluation>& runs, const RunSetSummary& s)
{
	ordered_json out;
	out["runs"] = ordered_json::array();
	for (const auto& r : runs) out["runs"].push_back(runToJson(r));
	ordered_json sum;
	sum["n"] = s.n;
	sum["percentiles"] = "linear interpolation between order statistics";
	sum["ate_rmse"] = toJson(s.ate_rmse);
	sum["final_drift_percent"] = toJson(s.final_drift_percent);
	sum["final_yaw_error_deg"] = toJson(s.final_yaw_error_deg);
	sum["max_yaw_error_deg"] = toJson(s.max_yaw_error_deg);
	sum["nees_mean"] = toJson(s.nees_mean);
	sum["slides"] = nullptr;
	if (s.slides)
		sum["slides"] = {{"runs", s.slides->runs},
		                 {"true_slides", s.slides->true_slides},
		                 {"detected", s.slides->detected},
		                 {"alerts", s.slides->alerts},
		                 {"matched_alerts", s.slides->matched_alerts},
		                 {"precision", s.slides->precision},
		                 {"recall", s.slides->recall}};
	sum["nees_test"] = s.nees_test ? neesTestToJson(*s.nees_test) : ordered_json(nullptr);
	if (!s.nees_test) sum["nees_test_skipped"] = s.nees_test_skipped;
	out["summary"] = sum;
	return out;
}

std::string runsToText(const std::vector<RunEvaluation>& runs, const RunSetSummary& s)
{
	std::ostringstream o;
	for (const auto& r : runs)
	{
		o << r.files.dir << ": " << (r.scenario.empty() ? "scenario unknown" : r.scenario);
		if (r.seed) o << " seed " << *r.seed;
		o << ", ATE RMSE " << fmt("%.3f", r.trajectory.ate.rmse) << " m, final drift "
		  << fmt("%.2f", r.trajectory.final_drift_percent) << " %, yaw error final "
		  << fmt("%.2f", r.final_yaw_error * kDeg) << " / max "
		  << fmt("%.2f", r.max_yaw_error * kDeg) << " deg";
		if (const auto& n = r.nees_stats)
			o << ", NEES " << fmt("%.2f", n->mean) << " (" << fmt("%.1f", 100 * n->inside_band)
			  << " % of samples in [" << fmt("%.3f", n->band_low) << ", "
			  << fmt("%.2f", n->band_high) << "]; x " << fmt("%.2f", n->mean_x) << ", y "
			  << fmt("%.2f", n->mean_y) << ", yaw " << fmt("%.2f", n->mean_yaw) << ")";
		if (const auto& sl = r.slides)
			o << ", slides " << sl->detected << "/" << sl->true_slides << " detected, "
			  << sl->matched_alerts << "/" << sl->alerts << " alerts matched";
		o << "\n";
	}
	o << "summary of " << s.n << " runs (median / p90 / mean):\n"
	  << summaryLine("ATE RMSE [m]", s.ate_rmse, "%.3f")
	  << summaryLine("final drift [%]", s.final_drift_percent, "%.2f")
	  << summaryLine("final yaw error [deg]", s.final_yaw_error_deg, "%.2f")
	  << summaryLine("max yaw error [deg]", s.max_yaw_error_deg, "%.2f")
	  << summaryLine("time-averaged NEES", s.nees_mean, "%.2f");
	if (s.slides)
		o << "  slides, pooled: precision " << fmt("%.2f", s.slides->precision) << " ("
		  << s.slides->matched_alerts << "/" << s.slides->alerts << " alerts), recall "
		  << fmt("%.2f", s.slides->recall) << " (" << s.slides->detected << "/"
		  << s.slides->true_slides << " slides)\n";
	if (const auto& m = s.nees_test)
		o << "  " << m->runs << "-run NEES test: " << fmt("%.2f", m->mean) << " over " << m->times
		  << " times, 95 % band [" << fmt("%.2f", m->band_low) << ", " << fmt("%.2f", m->band_high)
		  << "]: " << (m->inside ? "inside" : "OUTSIDE") << "; "
		  << fmt("%.1f", 100 * m->inside_share) << " % of the times inside\n";
	else
		o << "  N-run NEES test not done: " << s.nees_test_skipped << "\n";
	return o.str();
}

std::string runsToMarkdownRow(const std::string& name, const RunSetSummary& s)
{
	std::string test = "–";
	if (const auto& m = s.nees_test)
		test = fmt("%.2f", m->mean) + " [" + fmt("%.2f", m->band_low) + ", " +
		       fmt("%.2f", m->band_high) + "]" + (m->inside ? "" : " ✗");
	const double nan = std::nan("");
	return "| " + name + " | " + std::to_string(s.n) + " | " + fmt("%.3f", s.ate_rmse.median) +
	       " | " + fmt("%.3f", s.ate_rmse.p90) + " | " + fmt("%.2f", s.final_drift_percent.median) +
	       " | " + fmt("%.2f", s.final_yaw_error_deg.median) + " | " +
	       fmt("%.2f", s.max_yaw_error_deg.p90) + " | " + fmt("%.2f", s.nees_mean.median) + " | " +
	       test + " | " + fmt("%.2f", s.slides ? s.slides->precision : nan) + " | " +
	       fmt("%.2f", s.slides ? s.slides->recall : nan) + " |\n";
}
}  // namespace skidloc::eval
