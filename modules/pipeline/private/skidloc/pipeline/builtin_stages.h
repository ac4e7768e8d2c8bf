#pragma once
// The built-in stages of libskidloc_pipeline, created by class name from the default
// `pipeline:` (with modules/mapping's occupancy map): the slide monitor, the estimate files and
// the alert file. Defined here for register.cpp and stages.cpp.

#include <skidloc/monitor/alert_writer.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/replay_outputs.h>
#include <skidloc/pipeline/run.h>
#include <skidloc/pipeline/source.h>

#include <memory>
#include <optional>
#include <vector>

namespace skidloc
{
/** The slide monitor (`monitor:` or its params): returns, with each estimate, whether a slide
 *  alert is open (the `sliding` note) and the alerts that started or ended. summary.json:
 *  alerts, alerts_by_cause, alerts_by_kind, monitor_skipped_states. */
class SlideMonitorStage : public ConfigurableStage, public pipeline::EstimateMonitor
{
	DEFINE_MRPT_OBJECT(SlideMonitorStage, skidloc)
public:
	std::string name() const override { return "slide_monitor"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		// Its params, or else `monitor:` (the default list's entry has none).
		io::YamlSection y =
		    pipeline::builtinStageParams(params, ctx.config.monitor, ctx.config.file, "monitor");
		monitor::SlideMonitor::Parameters p;
		p.loadFrom(y);
		robot_ = ctx.config.robot;
		monitor_.emplace(p, monitor::SlideMonitor::minStableRadiusFor(robot_, p),
		                 [this](const monitor::SlideEvent& e, bool started) {
			                 alerts_.push_back({e, started});
		                 });
	}
	void checkWheels(const estimation::WheelSpeedSample& w) override
	{
		monitor_->onWheels(w, robot_.wheel_radius, robot_.track_width);
	}
	pipeline::MonitorReport check(const estimation::EstimatorState& st) override
	{
		pipeline::MonitorReport r;
		r.sliding = monitor_->update(st);
		r.alerts.swap(alerts_);
		return r;
	}
	std::vector<pipeline::AlertEvent> closeAll() override
	{
		monitor_->finish();
		return std::move(alerts_);
	}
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
	std::vector<pipeline::AlertEvent> alerts_;  ///< handed over by the monitor, not yet returned
	io::RobotConfig robot_;
};

/** trajectory.tum, states.csv (with the `sliding` note as `slide`) and, unless the run is set
 *  up without it, estimates.rawlog. summary.json: poses_written. */
class EstimateFilesStage : public ConfigurableStage, public pipeline::Sink
{
	DEFINE_MRPT_OBJECT(EstimateFilesStage, skidloc)
public:
	std::string name() const override { return "estimate_files"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		params.rejectUnknownKeys();
		out_ = std::make_unique<pipeline::ReplayOutputs>(ctx.outDir(),
		                                                 ctx.options.write_estimates_rawlog);
		if (ctx.recycler) out_->recycleInputsTo(ctx.recycler);
	}
	void onInput(const mrpt::serialization::CSerializable::Ptr& obj,
	             const pipeline::RawBytes& raw) override
	{
		out_->input(obj, raw);
	}
	void onEstimate(const estimation::EstimatorState& st,
	                const pipeline::EstimateNotes& notes) override
	{
		out_->estimate(st, notes.sliding);
	}
	void commit() override { out_->commit(); }
	void addToSummary(nlohmann::json& s) const override { s["poses_written"] = out_->estimates(); }

private:
	std::unique_ptr<pipeline::ReplayOutputs> out_;
};

/** alerts.jsonl: a line per alert start and end. */
class AlertFileStage : public ConfigurableStage, public pipeline::Sink
{
	DEFINE_MRPT_OBJECT(AlertFileStage, skidloc)
public:
	std::string name() const override { return "alert_file"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		params.rejectUnknownKeys();
		out_ = std::make_unique<monitor::AlertWriter>(ctx.outDir() + "/alerts.jsonl");
	}
	void onAlert(const pipeline::AlertEvent& a) override { out_->write(a.event, a.started); }
	void commit() override { out_->commit(); }

private:
	std::unique_ptr<monitor::AlertWriter> out_;
};
}  // namespace skidloc
