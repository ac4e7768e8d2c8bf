#pragma once
// `skidloc replay`: streams a rawlog through the estimator and writes the outputs.

#include <skidloc/pipeline/pipeline_config.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <string>

namespace skidloc::pipeline
{
struct ReplayOptions
{
	std::string rawlog;
	PipelineConfig config;
	std::string out_dir = "out";
	bool progress = false;               ///< progress line on stderr
	bool write_estimates_rawlog = true;  ///< estimates.rawlog (input + state observations)
	bool map = true;                     ///< OctoMap of the range observations (--no-map)
	bool static_pose = false;  ///< map every scan at the identity pose; no motion source needed
	std::string map_poses;     ///< TUM trajectory to map with instead of the estimates
};

struct ReplayResult
{
	nlohmann::json summary;  ///< what summary.json holds
	std::string error;       ///< empty on success; one line otherwise
	bool interrupted = false;
	std::string fallback;  ///< the estimator used instead of the requested one, if any
};

/** Runs the replay until the end of the rawlog, an error, or `stop` becoming true. Outputs
 *  written so far are always committed (trajectory.tum, states.csv, estimates.rawlog,
 *  alerts.jsonl, occupancy.csv, map.ot, map.bt, summary.json in out_dir). Throws only
 *  when the run cannot start (bad estimator, unwritable output folder, missing rawlog). */
ReplayResult runReplay(const ReplayOptions& options, const std::atomic<bool>& stop);

}  // namespace skidloc::pipeline
