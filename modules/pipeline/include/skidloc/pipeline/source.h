#pragma once
// Where a run's input comes from, and the stages it goes through: skidloc's pipeline.
//
//   Source ──objects──▶ PipelineRun: adapter → time order → estimator ──estimates──▶ stages
//
// A Source (RawlogSource for `replay`, DdsSource for `live`) pushes MRPT objects into a
// PipelineRun until its data ends, a stop is requested or it fails; runPipeline() (run.h) is
// the one function that runs any source, so replay and live share status, summary.json, the
// commit of the outputs and the error rules.
//
// Everything after the estimator is a Stage (stage.h, included here), in a list: by default
// the slide monitor, the estimate files, the alert file and the occupancy mapper (the config's
// `pipeline:` list replaces that list, to drop or reorder them), then the stages of code (the
// DDS publishers of `replay --dds` and `live`), then the config's `stages:`.

#include <skidloc/pipeline/read_ahead.h>
#include <skidloc/pipeline/stage.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <string>

namespace skidloc::pipeline
{
class PipelineRun;

/** How a source's data ended, when it did not fail (failures are thrown). */
struct SourceEnd
{
	bool interrupted = false;  ///< `stop` was seen before the data ended
	std::string truncated;     ///< non-empty: the data ended early, and how (a warning)
};

class Source
{
public:
	virtual ~Source() = default;

	/** summary.json's key naming the input ("rawlog" or "source") and its value. */
	virtual std::string summaryKey() const = 0;
	virtual std::string name() const = 0;
	/** A live source: samples may arrive out of order (live_reorder_window) and the mapper
	 *  drops scans when behind instead of making the source wait. */
	virtual bool live() const = 0;
	/** A complete record (a rawlog): data that ends without a motion source is an error. A
	 *  live stream may simply have been stopped before the wheels came. */
	virtual bool complete() const = 0;

	/** Hands every object to `run` (run.handle()) until the data ends or `stop` becomes
	 *  true; throws, with one line naming the input, when it cannot go on. */
	virtual SourceEnd feed(PipelineRun& run, const std::atomic<bool>& stop) = 0;

	/** The source's own part of summary.json, after the run (e.g. live's DDS statistics). */
	virtual void addToSummary(nlohmann::json&) const {}
	/** Where objects it handed over go back, to be destroyed on the thread that made them
	 *  (the rawlog's reading thread); null: nowhere (they are simply released). */
	virtual std::shared_ptr<ObjectRecycler> recycler() const { return nullptr; }
};
}  // namespace skidloc::pipeline
