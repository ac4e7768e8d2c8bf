#pragma once
// Where a run's input comes from, and what else it feeds: the two ends of skidloc's pipeline.
//
//   Source ──objects──▶ PipelineRun (adapter → time order → estimator → monitor → mapper →
//                                    files) ──estimates, alerts──▶ Stages
//
// A Source (RawlogSource for `replay`, DdsSource for `live`) pushes MRPT objects into a
// PipelineRun until its data ends, a stop is requested or it fails; runPipeline() (replay.h)
// is the one function that runs any source, so replay and live share status, summary.json,
// the commit of the outputs and the error rules. A Stage is fed every estimate and every
// slide alert (the DDS publishers are one), adds its own part to summary.json, and a stage
// that throws stops the run with one line naming it.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/monitor/slide_monitor.h>

#include <mrpt/rtti/CObject.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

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
};

class Stage
{
public:
	virtual ~Stage() = default;
	/** What errors and summary.json call it. */
	virtual std::string name() const = 0;
	virtual void onEstimate(const estimation::EstimatorState&) {}
	virtual void onAlert(const monitor::SlideEvent&, bool /*started*/) {}
	/** At the end of the run, before summary.json is written (e.g. wait for delivery). */
	virtual void finish() {}
	virtual void addToSummary(nlohmann::json&) const {}
};
struct PipelineConfig;
struct StageConfig;
}  // namespace skidloc::pipeline

namespace skidloc
{
/** A stage that a config's `stages:` list creates by class name (mrpt-rtti, like the
 *  estimators), so that a library loaded with --plugins can add one:
 *    stages:
 *      - {class_name: skidloc::DdsPublisher, params: {flush_timeout: 2.0}}
 *  Built in: skidloc::DdsPublisher. */
class ConfigurableStage : public mrpt::rtti::CObject, public pipeline::Stage
{
	DEFINE_VIRTUAL_MRPT_OBJECT(ConfigurableStage)
public:
	/** Reads `params` (unknown keys are errors: params.rejectUnknownKeys()); `out_dir` is the
	 *  run's output folder. Throws io::ConfigError naming the key. */
	virtual void initialize(const pipeline::PipelineConfig& config, const std::string& out_dir,
	                        io::YamlSection& params) = 0;
};
}  // namespace skidloc

namespace skidloc::pipeline
{
/** The registered stage classes. */
std::vector<std::string> registeredStages();
/** Creates and initialises the stage of `sc`. Throws io::ConfigError naming the list entry
 *  (`stages[i].class_name`) when the class is not a registered stage, or its key. */
std::shared_ptr<Stage> createStage(const PipelineConfig& config, const StageConfig& sc,
                                   const std::string& out_dir);
}  // namespace skidloc::pipeline
