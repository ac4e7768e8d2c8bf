#pragma once
// Where a run's input comes from, and the stages it goes through: skidloc's pipeline.
//
//   Source ──objects──▶ PipelineRun: adapter → time order → estimator ──estimates──▶ stages
//
// A Source (RawlogSource for `replay`, DdsSource for `live`) pushes MRPT objects into a
// PipelineRun until its data ends, a stop is requested or it fails; runPipeline() (replay.h)
// is the one function that runs any source, so replay and live share status, summary.json,
// the commit of the outputs and the error rules.
//
// Everything after the estimator is a Stage, in a list: by default the slide monitor, the
// estimate files, the alert file and the occupancy mapper (the config's `pipeline:` list
// replaces that list, to drop or reorder them), then the stages of code (the DDS publishers of
// `replay --dds` and `live`), then the config's `stages:`. Each stage sees every input object,
// may take observations (the mapper takes range scans), sees the wheel samples, every estimate
// and every slide alert, in list order, adds its own part to summary.json, and commits its
// files at the end. A stage that throws stops the run with one line naming it.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/read_ahead.h>

#include <mrpt/obs/CObservation.h>
#include <mrpt/rtti/CObject.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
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

/** What the stages before one found about the current estimate, for the stages after it
 *  (reset before each estimate). */
struct EstimateNotes
{
	bool sliding = false;  ///< the slide monitor: a slide alert is open (states.csv's `slide`)
};

class Stage
{
public:
	virtual ~Stage() = default;
	/** What errors and summary.json call it. */
	virtual std::string name() const = 0;
	/** Every input object as the source handed it over; `raw`, when not empty, is its bytes as
	 *  stored in the rawlog (estimates.rawlog repeats them). */
	virtual void onInput(const mrpt::serialization::CSerializable::Ptr&, const RawBytes&) {}
	/** Every observation (those of sensory frames too) whose time the run accepted (not a
	 *  time jump), before the estimator's adapter.
	 *  Returning true takes it: the stages after this one and the estimator do not see it (the
	 *  mapper takes the range scans it maps). */
	virtual bool onObservation(const mrpt::obs::CObservation::Ptr&) { return false; }
	/** Every wheel-speed sample, in time order, just before the estimator gets it. */
	virtual void onWheels(const estimation::WheelSpeedSample&) {}
	virtual void onEstimate(const estimation::EstimatorState&) {}
	/** What the run calls for every estimate: with what the stages before this one found
	 *  about it (the slide monitor's `sliding`). By default onEstimate(st); a stage that
	 *  reads the notes (the estimate files, a stage of code) overrides this one instead. */
	virtual void onNotedEstimate(const estimation::EstimatorState& st, const EstimateNotes&)
	{
		onEstimate(st);
	}
	virtual void onAlert(const monitor::SlideEvent&, bool /*started*/) {}
	/** At the end of the run, before summary.json is written (e.g. wait for delivery, write
	 *  a map). */
	virtual void finish() {}
	/** After summary.json's content is known: renames the stage's files onto their names. */
	virtual void commit() {}
	virtual void addToSummary(nlohmann::json&) const {}
	/** Its errors name the file or key they are about already: the run reports them as
	 *  they are, without "stage 'name': " (the built-in writers and the mapper). */
	virtual bool errorsNameTheirSource() const { return false; }
	/** After set-up: it has nothing to do in this run (the mapper with --no-map), and the run
	 *  leaves it out (summary.json's `stages` lists the others). */
	virtual bool idle() const { return false; }
	/** Input objects it keeps (onInput) go back to `r` once it is done with them, to be
	 *  destroyed on the reading thread (the estimate files; stages that keep none ignore it). */
	virtual void recycleInputsTo(std::shared_ptr<ObjectRecycler>) {}
};
struct PipelineConfig;
struct PipelineOptions;
struct StageConfig;

/** What a stage created by class name is set up with; valid during setUp() only, but the
 *  references it holds (config, options, notes) live as long as the run. Everything a stage
 *  is called with, `alert` included, happens on the pipeline's thread: one call at a time.
 *  Adding a virtual function to Stage changes its layout: a stage library is rebuilt
 *  against the skidloc it is loaded into. */
struct StageContext
{
	const PipelineConfig& config;
	const PipelineOptions& options;  ///< out_dir, map, static_pose, map_poses, stop, ...
	bool live = false;               ///< the source is live (samples may arrive late)
	/** The current estimate's notes: the stages before one write them, it reads them. */
	EstimateNotes& notes;
	/** Hands a slide alert to every stage of the run (the slide monitor's output). */
	std::function<void(const monitor::SlideEvent&, bool started)> alert;
};
}  // namespace skidloc::pipeline

namespace skidloc
{
/** A stage that a config's `pipeline:` or `stages:` list creates by class name (mrpt-rtti,
 *  like the estimators), so that a library loaded with --plugins can add one:
 *    stages:
 *      - {class_name: skidloc::DdsPublisher, params: {flush_timeout: 2.0}}
 *  Built in: skidloc::SlideMonitorStage, skidloc::EstimateFilesStage,
 *  skidloc::AlertFileStage, skidloc::OccupancyMapStage (the default `pipeline:`) and
 *  skidloc::DdsPublisher. */
class ConfigurableStage : public mrpt::rtti::CObject, public pipeline::Stage
{
	DEFINE_VIRTUAL_MRPT_OBJECT(ConfigurableStage)
public:
	/** Reads `params` (unknown keys are errors: params.rejectUnknownKeys()); `out_dir` is the
	 *  run's output folder. Throws io::ConfigError naming the key. By default: no params. */
	virtual void initialize(const pipeline::PipelineConfig& config, const std::string& out_dir,
	                        io::YamlSection& params);
	/** What the run calls: initialize(config, out_dir, params) unless a stage needs more of
	 *  the run (its options, the estimate notes, the alert hand-over). */
	virtual void setUp(const pipeline::StageContext& ctx, io::YamlSection& params);
};
}  // namespace skidloc

namespace skidloc::pipeline
{
/** A built-in stage's parameters: its list entry's `params` or, when it has none, the config's
 *  section of their own at the top level (`monitor:`, `mapping:`; `key`), whose errors then
 *  name `key.*`. Both given is an io::ConfigError naming the entry. */
io::YamlSection builtinStageParams(io::YamlSection& params, const mrpt::containers::yaml& section,
                                   const std::string& file, const std::string& key);
/** The pose of B in the world of an estimate (euler: roll, pitch, yaw, Z-Y-X), as
 *  trajectory.tum has it and the map is built at. */
io::StampedPose bodyPose(const estimation::EstimatorState& st);

/** The registered stage classes. */
std::vector<std::string> registeredStages();
/** Creates and sets up the stage of `sc`. Throws io::ConfigError naming the list entry
 *  (`stages[i].class_name`, `pipeline[i].class_name`) when the class is not a registered
 *  stage, or its key. */
std::shared_ptr<Stage> createStage(const StageContext& ctx, const StageConfig& sc);
}  // namespace skidloc::pipeline
