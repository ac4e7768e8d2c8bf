#pragma once
// A run: its options, its result, and runPipeline(), which takes any source through the
// estimator and the stages (source.h, stage.h) and writes the outputs; runReplay() is
// runPipeline() on a rawlog (`skidloc replay`).

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/read_ahead.h>
#include <skidloc/pipeline/source.h>

#include <mrpt/serialization/CSerializable.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** How a run is set up, whatever its source. */
struct PipelineOptions
{
	PipelineConfig config;
	std::string out_dir = "out";
	bool write_estimates_rawlog = true;  ///< estimates.rawlog (input + state observations)
	bool map = true;                     ///< OctoMap of the range observations (--no-map)
	bool static_pose = false;  ///< map every scan at the identity pose; no motion source needed
	std::string map_poses;     ///< TUM trajectory to map with instead of the estimates
	/** Stages of code (e.g. the DDS publishers), run after the config's `pipeline:` and
	 *  before its `stages:`, in this order. */
	std::vector<std::shared_ptr<Stage>> stages;
	const std::atomic<bool>* stop = nullptr;  ///< set by runPipeline(): ends the mapper's backlog
};

/** `replay`: a rawlog through the pipeline. */
struct ReplayOptions : PipelineOptions
{
	std::string rawlog;
	bool progress = false;            ///< progress line on stderr
	double rate = 0;                  ///< pace to data time / rate (1: real time); 0: at once
	std::size_t max_object_mb = 256;  ///< memory one rawlog object may take while read [MB]
	bool allow_truncated = false;     ///< a rawlog that ends early: a warning, status "truncated"
};

struct RunResult
{
	nlohmann::json summary;  ///< what summary.json holds
	std::string error;       ///< empty on success; one line otherwise
	bool interrupted = false;
	std::string fallback;  ///< the estimator used instead of the requested one, if any
	// What summary.json says of these, typed: what a caller reads instead of its keys.
	double duration = 0;            ///< of the data [s] (`duration`)
	std::size_t wheel_samples = 0;  ///< given to the estimator (`samples.wheel_speeds`)
	/** `warnings`, but those the stages add themselves (e.g. the mapper's) */
	std::vector<std::string> warnings;
};

/** The pipeline without its source: objects in (rawlog objects, or the MRPT observations a
 *  live source makes), filters → estimator → monitors → sinks (stage.h). Throws like
 *  runPipeline() when the run cannot start. */
class PipelineRun
{
public:
	PipelineRun(const PipelineOptions& o, const Source& source);
	~PipelineRun();
	/** One input object; `raw`, when given, is its bytes as stored in the rawlog, which
	 *  estimates.rawlog then repeats instead of serialising the object again. */
	void handle(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw = {});
	/** Flushes the time orderer and the estimator, then finishes the monitors (their last
	 *  alerts go to the sinks) and the sinks (the mapper writes its map files), each once;
	 *  throws the first error (StageList). */
	void finish();
	nlohmann::json summary(double wall_time, const std::string& status,
	                       const std::string& error) const;
	/** Renames the streamed outputs onto their final names. */
	void commitOutputs();
	bool hasMotionSource() const;
	double lastTime() const;
	/** Of the data so far [s] (0 before any time). */
	double duration() const;
	std::size_t wheelSamples() const;
	/** The run's own warnings (summary.json's, without the source's). */
	std::vector<std::string> warnings() const;
	const std::string& fellBackTo() const;

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};

/** Runs `source` through the pipeline until its data ends, an error, or `stop` becoming true:
 *  what `replay` and `live` both are. Outputs written so far are always committed
 *  (trajectory.tum, states.csv, estimates.rawlog, alerts.jsonl, occupancy.csv, map.ot, map.bt,
 *  summary.json in out_dir). Throws only when the run cannot start (bad estimator, unwritable
 *  output folder). */
RunResult runPipeline(Source& source, const PipelineOptions& options,
                      const std::atomic<bool>& stop);

/** runPipeline() on a RawlogSource (throws, too, when the rawlog cannot be opened). */
RunResult runReplay(const ReplayOptions& options, const std::atomic<bool>& stop);

}  // namespace skidloc::pipeline
