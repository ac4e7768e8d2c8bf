#pragma once
// One replay run against its simulator ground truth, for `eval --runs`: trajectory accuracy,
// yaw errors, the consistency of the published covariance and the slide alerts' scores.

#include <skidloc/eval/consistency.h>
#include <skidloc/eval/run_files.h>
#include <skidloc/eval/slide_scoring.h>
#include <skidloc/eval/trajectory_metrics.h>

#include <optional>
#include <string>

namespace skidloc::eval
{
struct RunEvaluation
{
	RunFiles files;
	std::string scenario;            ///< from X.slides.json or the X.gt.tum header, "" if unknown
	std::optional<long long> seed;   ///< likewise
	TrajectoryMetrics trajectory;    ///< no alignment, RPE over 1 m
	double final_yaw_error = 0;      ///< |truth − estimate| at the last matched sample [rad]
	double max_yaw_error = 0;        ///< over the run [rad]
	std::string yaw_source;          ///< "truth.csv" (with states.csv) or "gt.tum"
	std::optional<NeesSeries> nees;  ///< with truth.csv and the covariance columns of states.csv
	std::optional<NeesStats> nees_stats;
	std::optional<SlideScore> slides;  ///< with X.slides.json and DIR/alerts.jsonl

	/** Reads the run's files. Throws io::InputError (naming the file) for unreadable ones and
	 *  std::invalid_argument when estimate and ground truth share fewer than 2 times. */
	static RunEvaluation of(const RunFiles& files);
};
}  // namespace skidloc::eval
