#pragma once
// The stages a run's estimates go through, by role (MOLA's and mp2p_icp's shape: one data
// callback each): an ObservationFilter may take observations before the estimator (the
// mapper takes range scans), an EstimateMonitor returns typed events with each estimate (the
// slide monitor's alerts), a Sink is handed inputs, wheel samples, estimates and events and
// commits its files at the end. A Stage plays one or more of them; the run (StageList) calls
// them, hands the monitors' events to the sinks, and names a stage that throws in the one
// line that stops the run. docs/howto-write-a-stage.md writes one.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/read_ahead.h>

#include <mrpt/obs/CObservation.h>
#include <mrpt/rtti/CObject.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** A slide alert starting or ending: what a monitor returns and every sink is handed. */
struct AlertEvent
{
	monitor::SlideEvent event;
	bool started = false;  ///< true when it starts; it is handed again, complete, when it ends
};

/** What the monitors found about one estimate. */
struct MonitorReport
{
	bool sliding = false;            ///< a slide alert is open (states.csv's `slide`)
	std::vector<AlertEvent> alerts;  ///< started or ended with this estimate, in order
};

/** What the sinks are told about each estimate besides the estimate: the monitors' findings
 *  (every monitor runs before any sink sees the estimate). */
struct EstimateNotes
{
	bool sliding = false;  ///< some monitor's slide alert is open
};

/** An entry of the run's stage list: a name, its part of summary.json, and one or more of
 *  the roles below, which the run finds by dynamic_cast when the stage is added:
 *
 *    ObservationFilter  sees each observation first and may take it (the mapper's scans)
 *    EstimateMonitor    returns typed events with each estimate (the slide monitor)
 *    Sink               is handed inputs, wheel samples, estimates and events; writes
 *
 *  The run owns the plumbing: it calls the roles in list order within each role, hands the
 *  monitors' events to the sinks, names a stage in its errors, and gives stages that keep
 *  input objects the source's recycler (StageContext::recycler). */
class Stage
{
public:
	virtual ~Stage() = default;
	/** What errors and summary.json call it. */
	virtual std::string name() const = 0;
	/** Its report: its part of summary.json, after the run. */
	virtual void addToSummary(nlohmann::json&) const {}
	/** After set-up: it has nothing to do in this run (the mapper with --no-map), and the run
	 *  leaves it out (summary.json's `stages` lists the others). */
	virtual bool idle() const { return false; }
};

/** Sees every observation (those of sensory frames too) whose time the run accepted (not a
 *  time jump), before the estimator's adapter. */
class ObservationFilter
{
public:
	virtual ~ObservationFilter() = default;
	/** True takes it: the filters after this one and the estimator do not see it. */
	virtual bool take(const mrpt::obs::CObservation::Ptr&) = 0;
};

/** Checks the estimates and returns what it finds, instead of handing it sideways. Its
 *  calls are named apart from a Sink's, so that one class can be both. */
class EstimateMonitor
{
public:
	virtual ~EstimateMonitor() = default;
	/** Every wheel-speed sample, in time order, just before the estimator gets it. */
	virtual void checkWheels(const estimation::WheelSpeedSample&) {}
	virtual MonitorReport check(const estimation::EstimatorState&) = 0;
	/** At the end of the data: the alerts it closes (handed to the sinks before they finish). */
	virtual std::vector<AlertEvent> closeAll() { return {}; }
};

/** Where the run's data ends up: files, publishers, statistics. */
class Sink
{
public:
	virtual ~Sink() = default;
	/** Every input object as the source handed it over; `raw`, when not empty, is its bytes as
	 *  stored in the rawlog (estimates.rawlog repeats them). */
	virtual void onInput(const mrpt::serialization::CSerializable::Ptr&, const RawBytes&) {}
	/** Every wheel-speed sample, in time order, just before the estimator gets it. */
	virtual void onWheels(const estimation::WheelSpeedSample&) {}
	/** Every estimate, after the monitors' alerts of it (onAlert) and with their notes. */
	virtual void onEstimate(const estimation::EstimatorState&, const EstimateNotes&) {}
	virtual void onAlert(const AlertEvent&) {}
	/** At the end of the run, after the monitors' last alerts and before summary.json is
	 *  written (e.g. wait for delivery, write a map). */
	virtual void finish() {}
	/** After summary.json's content is known: renames the sink's files onto their names. It is
	 *  called for every sink, also after an error. */
	virtual void commit() {}
};

struct PipelineConfig;
struct PipelineOptions;
struct StageConfig;

/** What a stage created by class name is set up with; valid during setUp() only, but the
 *  references it holds (config, options) live as long as the run. Everything a stage is
 *  called with happens on the pipeline's thread: one call at a time.
 *  Adding a virtual function to a role changes its layout: a stage library is rebuilt
 *  against the skidloc it is loaded into. */
struct StageContext
{
	const PipelineConfig& config;
	const PipelineOptions& options;  ///< map, static_pose, map_poses, stop, ... (run.h)
	bool live = false;               ///< the source is live (samples may arrive late)
	/** Where input objects a stage keeps (Sink::onInput) go once it is done with them, to be
	 *  destroyed on the reading thread; null when the source has none (they are then simply
	 *  released). */
	std::shared_ptr<ObjectRecycler> recycler;
	/** The run's output folder (options.out_dir; here so that a stage needs no run.h). */
	const std::string& outDir() const;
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
	/** Reads `params` (unknown keys are errors: params.rejectUnknownKeys()); the output folder
	 *  is ctx.outDir(). Throws io::ConfigError naming the key. By default: no params. */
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
