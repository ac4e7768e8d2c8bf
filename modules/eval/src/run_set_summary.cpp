#include <skidloc/eval/run_set_summary.h>

#include <cmath>
#include <stdexcept>

namespace skidloc::eval
{
namespace
{
constexpr double kDeg = 180.0 / M_PI;

PooledSlides poolSlides(const std::vector<RunEvaluation>& runs)
{
	PooledSlides p;
	for (const auto& r : runs)
	{
		if (!r.slides) continue;
		++p.runs;
		p.true_slides += r.slides->true_slides;
		p.detected += r.slides->detected;
		p.alerts += r.slides->alerts;
		p.matched_alerts += r.slides->matched_alerts;
	}
	if (p.alerts) p.precision = double(p.matched_alerts) / p.alerts;
	if (p.true_slides) p.recall = double(p.detected) / p.true_slides;
	return p;
}

/** "" when the N-run test can run, else why not. */
std::string whyNoNeesTest(const std::vector<RunEvaluation>& runs)
{
	if (runs.size() < 2) return "needs at least 2 runs";
	for (const auto& r : runs)
	{
		if (!r.nees)
			return r.files.dir +
			       " has no NEES (needs X.truth.csv and the covariance columns "
			       "of states.csv)";
		if (r.scenario.empty()) return r.files.dir + ": scenario unknown";
		if (r.scenario != runs.front().scenario)
			return "the runs are of different scenarios (" + runs.front().scenario + ", " +
			       r.scenario + ")";
	}
	return "";
}
}  // namespace

RunSetSummary RunSetSummary::of(const std::vector<RunEvaluation>& runs)
{
	RunSetSummary s;
	s.n = runs.size();
	std::vector<double> ate, drift, final_yaw, max_yaw, nees;
	for (const auto& r : runs)
	{
		ate.push_back(r.trajectory.ate.rmse);
		drift.push_back(r.trajectory.final_drift_percent);
		final_yaw.push_back(r.final_yaw_error * kDeg);
		max_yaw.push_back(r.max_yaw_error * kDeg);
		if (r.nees_stats) nees.push_back(r.nees_stats->mean);
	}
	s.ate_rmse = SampleSummary::of(ate);
	s.final_drift_percent = SampleSummary::of(drift);
	s.final_yaw_error_deg = SampleSummary::of(final_yaw);
	s.max_yaw_error_deg = SampleSummary::of(max_yaw);
	s.nees_mean = SampleSummary::of(nees);
	const auto pooled = poolSlides(runs);
	if (pooled.runs) s.slides = pooled;
	s.nees_test_skipped = whyNoNeesTest(runs);
	if (!s.nees_test_skipped.empty()) return s;
	std::vector<NeesSeries> series;
	for (const auto& r : runs) series.push_back(*r.nees);
	try
	{
		s.nees_test = MultiRunNees::of(series);
	}
	catch (const std::invalid_argument& e)
	{
		s.nees_test_skipped = e.what();
	}
	return s;
}
}  // namespace skidloc::eval
