#pragma once
// Statistics over many runs (`eval --runs`): order statistics of each run's errors, the slide
// alerts pooled over the runs, and the N-run NEES test when the runs allow it.

#include <skidloc/eval/consistency.h>
#include <skidloc/eval/run_evaluation.h>
#include <skidloc/eval/sample_summary.h>

#include <optional>
#include <string>
#include <vector>

namespace skidloc::eval
{
struct PooledSlides
{
	std::size_t runs = 0;  ///< runs with slides and alerts
	std::size_t true_slides = 0, detected = 0, alerts = 0, matched_alerts = 0;
	double precision = 1, recall = 1;  ///< Σ matched / Σ alerts, Σ detected / Σ true (1 if 0/0)
};

struct RunSetSummary
{
	std::size_t n = 0;                      ///< runs
	SampleSummary ate_rmse;                 ///< [m]
	SampleSummary final_drift_percent;      ///< [%]
	SampleSummary final_yaw_error_deg;      ///< [deg]
	SampleSummary max_yaw_error_deg;        ///< [deg]
	SampleSummary nees_mean;                ///< of the runs' time-averaged NEES [–]
	std::optional<PooledSlides> slides;     ///< when any run has slide scores
	std::optional<MultiRunNees> nees_test;  ///< the N-run test, when the runs allow it
	std::string nees_test_skipped;          ///< otherwise why not

	/** The N-run NEES test needs ≥ 2 runs, each with NEES, all of one known scenario, sharing
	 *  their sample times (MultiRunNees::of). */
	static RunSetSummary of(const std::vector<RunEvaluation>& runs);
};
}  // namespace skidloc::eval
