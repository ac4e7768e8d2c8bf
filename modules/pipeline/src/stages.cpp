// Stages created by class name from a config's `pipeline:` and `stages:` lists, and the
// built-in ones: the slide monitor, the estimate files, the alert file, the occupancy mapper
// (the default `pipeline:`); the DDS publisher is modules/dds's (dds_stages.h).

#include <skidloc/dynamics/stability.h>
#include <skidloc/dynamics/steady_turn.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mapping/occupancy_mapper.h>
#include <skidloc/monitor/alert_writer.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/replay.h>
#include <skidloc/pipeline/replay_outputs.h>
#include <skidloc/pipeline/source.h>

#include <mrpt/core/initializer.h>

#include <optional>

IMPLEMENTS_VIRTUAL_MRPT_OBJECT(ConfigurableStage, mrpt::rtti::CObject, skidloc)

namespace skidloc
{
void ConfigurableStage::initialize(const pipeline::PipelineConfig&, const std::string&,
                                   io::YamlSection& params)
{
	params.rejectUnknownKeys();
}

void ConfigurableStage::setUp(const pipeline::StageContext& ctx, io::YamlSection& params)
{
	initialize(ctx.config, ctx.options.out_dir, params);
}

namespace
{
/** A built-in stage's parameters given both in its list entry and in the section of their
 *  own at the config's top level (`monitor:`, `mapping:`): an error naming the entry. */
[[noreturn]] void givenTwice(const io::YamlSection& params, const std::string& key)
{
	throw io::ConfigError(params.file() + ": key '" + params.path() +
	                      "': the parameters are also given in `" + key +
	                      ":`: give them in one place");
}

/** R_min of the slide monitor's stability margin, chosen by monitor.stability_model. */
monitor::SlideMonitor::MinStableRadius minStableRadius(const io::RobotConfig& r,
                                                       const monitor::SlideMonitor::Parameters& p)
{
	if (p.stability_model == "derived")
	{
		auto b = std::make_shared<dynamics::DerivedStabilityBoundary>(
		    r.dynamicsParams(), dynamics::builtinMaterials().at(p.stability_terrain));
		return [b](double wl, double wr) { return (*b)(wl, wr); };
	}
	const double r_min = dynamics::minStableTurningRadius(
	    {r.wheel_radius, r.track_width, r.wheelbase, r.mass, r.yaw_inertia});  // eq. (31)
	return [r_min](double, double) { return r_min; };
}
}  // namespace

/** The slide monitor (`monitor:` or its params): sets the estimate's `sliding` note and hands
 *  its alerts to every stage. summary.json: alerts, alerts_by_cause, alerts_by_kind,
 *  monitor_skipped_states. */
class SlideMonitorStage : public ConfigurableStage
{
	DEFINE_MRPT_OBJECT(SlideMonitorStage, skidloc)
public:
	std::string name() const override { return "slide_monitor"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		// Its params, or else `monitor:` (the default list's entry has none).
		const auto& section = ctx.config.monitor;
		const bool in_section = section.isMap() && !section.asMap().empty();
		if (!params.empty() && in_section) givenTwice(params, "monitor");
		io::YamlSection y =
		    params.empty() ? io::YamlSection(section, ctx.config.file, "monitor") : params;
		monitor::SlideMonitor::Parameters p;
		p.loadFrom(y);
		notes_ = &ctx.notes;
		robot_ = ctx.config.robot;
		monitor_.emplace(p, minStableRadius(robot_, p), ctx.alert);
	}
	void onWheels(const estimation::WheelSpeedSample& w) override
	{
		monitor_->onWheels(w, robot_.wheel_radius, robot_.track_width);
	}
	void onEstimate(const estimation::EstimatorState& st) override
	{
		notes_->sliding = monitor_->update(st);
	}
	void finish() override { monitor_->finish(); }
	void addToSummary(nlohmann::json& s) const override
	{
		nlohmann::json alerts = nlohmann::json::object(), kinds = nlohmann::json::object();
		std::size_t n = 0;
		for (const auto& [k, v] : monitor_->counts())
		{
			alerts[monitor::toString(k)] = v, n += v;
			const char* kind = monitor::toString(monitor::kindOf(k));
			kinds[kind] = kinds.value(kind, std::size_t{0}) + v;
		}
		s["alerts"] = n;
		s["alerts_by_cause"] = alerts;
		s["alerts_by_kind"] = kinds;
		if (monitor_->skipped()) s["monitor_skipped_states"] = monitor_->skipped();
	}

private:
	std::optional<monitor::SlideMonitor> monitor_;
	pipeline::EstimateNotes* notes_ = nullptr;
	io::RobotConfig robot_;
};

/** trajectory.tum, states.csv (with the `sliding` note as `slide`) and, unless the run is set
 *  up without it, estimates.rawlog. summary.json: poses_written. */
class EstimateFilesStage : public ConfigurableStage
{
	DEFINE_MRPT_OBJECT(EstimateFilesStage, skidloc)
public:
	std::string name() const override { return "estimate_files"; }
	bool errorsNameTheirSource() const override { return true; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		params.rejectUnknownKeys();
		out_ = std::make_unique<pipeline::ReplayOutputs>(ctx.options.out_dir,
		                                                 ctx.options.write_estimates_rawlog);
	}
	void onInput(const mrpt::serialization::CSerializable::Ptr& obj,
	             const pipeline::RawBytes& raw) override
	{
		out_->input(obj, raw);
	}
	void onNotedEstimate(const estimation::EstimatorState& st,
	                     const pipeline::EstimateNotes& notes) override
	{
		out_->estimate(st, notes.sliding);
	}
	void commit() override { out_->commit(); }
	void addToSummary(nlohmann::json& s) const override { s["poses_written"] = out_->estimates(); }
	void recycleInputsTo(std::shared_ptr<pipeline::ObjectRecycler> r) override
	{
		out_->recycleInputsTo(std::move(r));
	}

private:
	std::unique_ptr<pipeline::ReplayOutputs> out_;
};

/** alerts.jsonl: a line per alert start and end. */
class AlertFileStage : public ConfigurableStage
{
	DEFINE_MRPT_OBJECT(AlertFileStage, skidloc)
public:
	std::string name() const override { return "alert_file"; }
	bool errorsNameTheirSource() const override { return true; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		params.rejectUnknownKeys();
		out_ = std::make_unique<monitor::AlertWriter>(ctx.options.out_dir + "/alerts.jsonl");
	}
	void onAlert(const monitor::SlideEvent& e, bool started) override { out_->write(e, started); }
	void commit() override { out_->commit(); }

private:
	std::unique_ptr<monitor::AlertWriter> out_;
};

/** The OctoMap of the range observations along the estimates (`mapping:` or its params):
 *  map.ot, map.bt, occupancy.csv. Off with --no-map or `enabled: false`. summary.json:
 *  mapping, and its warnings. */
class OccupancyMapStage : public ConfigurableStage
{
	DEFINE_MRPT_OBJECT(OccupancyMapStage, skidloc)
public:
	std::string name() const override { return "occupancy_map"; }
	bool errorsNameTheirSource() const override { return true; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		const auto& o = ctx.options;
		mapping::MappingConfig mc = ctx.config.mapping;
		if (!params.empty())  // its params, or else `mapping:`
		{
			if (ctx.config.mapping_given) givenTwice(params, "mapping");
			mc = mapping::MappingConfig::fromYaml(params);
		}
		if (!o.map || !mc.enabled) return;  // --no-map, `enabled: false`: a stage that does nothing
		mapper_ = std::make_unique<mapping::OccupancyMapper>(
		    mc, o.out_dir,
		    ctx.live ? mapping::OccupancyMapper::WhenBehind::Drop
		             : mapping::OccupancyMapper::WhenBehind::Wait);
		mapper_->stopOn(o.stop);
		if (o.static_pose)
			mapper_->useStaticPose();
		else if (!o.map_poses.empty())
		{
			mapping::PoseHistory h(-1);
			for (const auto& p : io::readTum(o.map_poses)) h.push(p);
			mapper_->usePoses(std::move(h));
		}
	}
	bool idle() const override { return !mapper_; }
	bool onObservation(const mrpt::obs::CObservation::Ptr& obs) override
	{
		return mapper_ && mapper_->observe(obs);
	}
	void onEstimate(const estimation::EstimatorState& st) override
	{
		if (mapper_) mapper_->onPose(pipeline::bodyPose(st));
	}
	void finish() override
	{
		if (mapper_) mapper_->finish();
	}
	void commit() override
	{
		if (mapper_) mapper_->commit();
	}
	void addToSummary(nlohmann::json& s) const override
	{
		if (!mapper_) return;
		s["mapping"] = mapper_->summary();
		for (const auto& w : mapper_->warnings()) s["warnings"].push_back(w);
	}

private:
	std::unique_ptr<mapping::OccupancyMapper> mapper_;  ///< null: not mapping
};

}  // namespace skidloc

IMPLEMENTS_MRPT_OBJECT(SlideMonitorStage, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(EstimateFilesStage, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(AlertFileStage, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(OccupancyMapStage, skidloc::ConfigurableStage, skidloc)

MRPT_INITIALIZER(skidloc_register_stages)
{
	mrpt::rtti::registerClass(CLASS_ID(skidloc::ConfigurableStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::SlideMonitorStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::EstimateFilesStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::AlertFileStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::OccupancyMapStage));
}

namespace skidloc::pipeline
{
std::vector<std::string> registeredStages()
{
	std::vector<std::string> names;
	for (const auto* c :
	     mrpt::rtti::getAllRegisteredClassesChildrenOf(CLASS_ID(skidloc::ConfigurableStage)))
		if (c->ptrCreateObject) names.emplace_back(c->className);
	return names;
}

std::shared_ptr<Stage> createStage(const StageContext& ctx, const StageConfig& sc)
{
	const auto* id = mrpt::rtti::findRegisteredClass(sc.class_name);
	if (!id || !id->derivedFrom(CLASS_ID(skidloc::ConfigurableStage)) || !id->ptrCreateObject)
	{
		std::string known;
		for (const auto& n : registeredStages()) known += (known.empty() ? "" : ", ") + n;
		throw io::ConfigError(ctx.config.file + ": key '" + sc.path + ".class_name': '" +
		                      sc.class_name +
		                      (id ? "' is not a concrete skidloc::ConfigurableStage"
		                          : "' is not a registered stage (load the library that defines "
		                            "it with --plugins LIB.so)") +
		                      "; registered stages: " + (known.empty() ? "none" : known));
	}
	auto st = std::dynamic_pointer_cast<skidloc::ConfigurableStage>(id->createObject());
	io::YamlSection p(sc.params, ctx.config.file, sc.path + ".params");
	st->setUp(ctx, p);
	return st;
}

}  // namespace skidloc::pipeline
