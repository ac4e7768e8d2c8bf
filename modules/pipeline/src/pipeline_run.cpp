#include <skidloc/io/atomic_file.h>
#include <skidloc/io/class_cast.h>
#include <skidloc/io/rawlog_items.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/monitor/slide_monitor.h>
#include <skidloc/pipeline/data_checks.h>
#include <skidloc/pipeline/estimator_gate.h>
#include <skidloc/pipeline/observation_adapter.h>
#include <skidloc/pipeline/output_folder.h>
#include <skidloc/pipeline/read_ahead.h>
#include <skidloc/pipeline/replay_outputs.h>
#include <skidloc/pipeline/run.h>
#include <skidloc/pipeline/run_summary.h>
#include <skidloc/pipeline/stage_list.h>
#include <skidloc/pipeline/time_jump_filter.h>
#include <skidloc/pipeline/time_orderer.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace skidloc::pipeline
{
namespace
{
using nlohmann::json;

/** A built-in stage listed twice (in `pipeline:` and `stages:` together) would write the
 *  same files twice: an error naming the second entry. */
void rejectDuplicateBuiltins(const PipelineConfig& c, const std::vector<StageConfig>& list)
{
	const auto& builtin = PipelineConfig::builtinStages();
	for (std::size_t i = 0; i < list.size(); ++i)
		for (std::size_t j = 0; j < i; ++j)
			if (list[j].class_name == list[i].class_name &&
			    std::find(builtin.begin(), builtin.end(), list[i].class_name) != builtin.end())
				throw io::ConfigError(c.file + ": key '" + list[i].path + ".class_name': '" +
				                      list[i].class_name + "' is already " + list[j].path +
				                      (c.pipeline ? "" : " (of the default `pipeline:`)") +
				                      ": a built-in stage runs once");
}

}  // namespace

/** The per-run state: adapter → time order → estimator → stages. */
class PipelineRun::Impl
{
public:
	Impl(const PipelineOptions& o, const Source& src)
	    : opt_(o),
	      live_(src.live()),
	      source_key_(src.summaryKey()),
	      source_name_(src.name()),
	      adapter_(o.config.robot, o.config.wheel_speeds),
	      checks_(o.config.robot),
	      out_dir_(prepareOutputFolder(o.out_dir)),
	      orderer_(live_ ? o.config.live_reorder_window : o.config.reorder_window, live_,
	               live_ ? std::max(1.0, o.config.reorder_window) : -1.0),
	      jumps_(o.config.max_time_jump),
	      gate_(makeEstimator(o.config, o.config.estimator_class, o.config.estimator_params),
	            o.config.fallback_estimator,
	            [&](const std::string& cls)
	            {
		            PipelineConfig c = o.config;
		            c.scheme.reset();
		            return makeEstimator(c, cls, mrpt::containers::yaml::Map());
	            })
	{
		// The pipeline's stages (`pipeline:` or the default list), those of code (e.g. the
		// DDS publishers), the config's `stages:`.
		const StageContext ctx{o.config, o, live_, src.recycler()};
		const auto own = o.config.pipelineStages();
		auto all = own;
		all.insert(all.end(), o.config.stages.begin(), o.config.stages.end());
		rejectDuplicateBuiltins(o.config, all);
		for (const auto& sc : own) stages_.add(createStage(ctx, sc));
		for (const auto& st : o.stages) stages_.add(st);
		for (const auto& sc : o.config.stages) stages_.add(createStage(ctx, sc));
	}

	void handle(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw)
	{
		++objects_handled_;
		stages_.input(obj, raw);
		const bool known = io::forEachItem(
		    obj, [&](const mrpt::obs::CObservation::Ptr& o) { handleObservation(o); },
		    [&](const auto& a)
		    {
			    if (auto s = adapter_.fromAction(*a)) route(*s);
		    });
		if (!known) ++other_objects_;
	}

	/** Flushes the time orderer and the estimator, then finishes the stages (StageList). */
	void finish()
	{
		flushPending(last_time_);
		orderer_.flush(release());
		gate_.finish(sink());
		stages_.finish();
	}

	json summary(double wall_time, const std::string& status, const std::string& error) const
	{
		json s;
		s[source_key_] = source_name_;
		s["config"] = opt_.config.file;
		s["estimator"] =
		    gate_.fellBackTo().empty() ? opt_.config.estimator_class : gate_.fellBackTo();
		if (!gate_.fellBackTo().empty()) s["estimator_requested"] = opt_.config.estimator_class;
		if (opt_.config.scheme) s["scheme"] = *opt_.config.scheme;
		s["objects_read"] = objects_handled_;  // read ahead but not handled (Ctrl-C) do not count
		s["observations"] = observations_;
		s["other_objects"] = other_objects_;
		s["samples"] = {{"imu", gate_.imuSamples()},
		                {"wheel_speeds", gate_.wheelSamples()},
		                {"odometry_increments", gate_.odometrySamples()}};
		std::size_t total = 0;
		json sk = json::object();
		adapter_.skipped().forEach(
		    [&](const char* k, std::size_t v)
		    {
			    if (v) sk[k] = v, total += v;
		    });
		if (orderer_.late()) sk["late"] = orderer_.late(), total += orderer_.late();
		if (orderer_.passedLate()) s["samples_out_of_order"] = orderer_.passedLate();
		s["skipped"] = sk;
		s["skipped_total"] = total;
		s["estimator_events"] = json::object();
		for (const auto& [k, v] : gate_.estimator().events()) s["estimator_events"][k] = v;
		const bool have_t = first_time_ <= last_time_;
		s["data_start"] = have_t ? json(first_time_) : json(nullptr);
		s["data_end"] = have_t ? json(last_time_) : json(nullptr);
		const double duration = this->duration();
		s["duration"] = duration;
		s["wall_time"] = wall_time;
		s["realtime_factor"] = wall_time > 0 ? json(duration / wall_time) : json(nullptr);
		const auto st = gate_.estimator().state();
		s["final_pose"] = {{"x", st.position.x()},
		                   {"y", st.position.y()},
		                   {"z", st.position.z()},
		                   {"yaw", st.euler.z()}};
		if (std::isfinite(st.calibration.s0))
			s["calibration"] = calibrationSummary(st, opt_.config);
		s["status"] = status;
		if (!error.empty()) s["error"] = error;
		const json warnings = this->warnings();
		if (const auto& e = adapter_.encoders(); e.windowedReadings() > 0)
			s["wheel_speeds"] = {{"encoder_step_ticks", e.step()},
			                     {"window", e.window()},
			                     {"readings_windowed", e.windowedReadings()}};
		if (const auto q = checks_.yawRateRatio()) s["wheel_to_gyro_yaw_rate"] = *q;
		if (!warnings.empty()) s["warnings"] = warnings;
		stages_.report(s);
		return s;
	}

	bool hasMotionSource() const { return gate_.wheelSamples() + gate_.odometrySamples() > 0; }
	double duration() const { return first_time_ <= last_time_ ? last_time_ - first_time_ : 0.0; }
	std::size_t wheelSamples() const { return gate_.wheelSamples(); }
	std::vector<std::string> warnings() const
	{
		std::vector<std::string> w;
		if (!warning_.empty()) w.push_back(warning_);
		for (const auto& c : checks_.warnings()) w.push_back(c);
		if (const auto e = adapter_.encoders().warning()) w.push_back(*e);
		return w;
	}
	/** The sinks' commit(); the first error (e.g. of the estimate files' writing thread) is
	 *  thrown after the other sinks committed theirs. */
	void commitOutputs() { stages_.commit(); }
	double lastTime() const { return last_time_; }
	const std::string& fellBackTo() const { return gate_.fellBackTo(); }

private:
	const PipelineOptions& opt_;
	const bool live_;
	const std::string source_key_, source_name_;
	ObservationAdapter adapter_;
	DataChecks checks_;
	const std::string out_dir_;  ///< created before anything else (its error comes first)
	TimeOrderer orderer_;
	TimeJumpFilter jumps_;
	EstimatorGate gate_;
	StageList stages_;
	std::vector<Sample> pending_;  ///< samples waiting for a timestamp
	double first_time_ = INFINITY, last_time_ = -INFINITY;
	std::size_t observations_ = 0, other_objects_ = 0, objects_handled_ = 0;
	std::string warning_;

	// Built once: a std::function per sample would allocate in the per-sample path.
	const EstimatorGate::OnEstimate sink_ = [this](const estimation::EstimatorState& st)
	{ stages_.estimate(st); };
	const std::function<void(const Sample&)> release_ = [this](const Sample& s)
	{
		if (const auto* w = std::get_if<estimation::WheelSpeedSample>(&s))
		{
			stages_.wheels(*w);
			checks_.onWheels(*w);
		}
		else if (const auto* i = std::get_if<estimation::ImuSample>(&s))
			checks_.onImu(*i);
		const bool was = gate_.fellBackTo().empty();
		gate_.feed(s, sink_);
		if (was && !gate_.fellBackTo().empty())
			warning_ = "no IMU data: estimator '" + opt_.config.estimator_class +
			           "' needs one, using '" + gate_.fellBackTo() + "' instead";
	};
	const EstimatorGate::OnEstimate& sink() const { return sink_; }
	const std::function<void(const Sample&)>& release() const { return release_; }

	void handleObservation(const mrpt::obs::CObservation::Ptr& o)
	{
		++observations_;
		const double t = toSeconds(o->timestamp);
		if (t != kUnknownTime && std::isfinite(t))
		{
			if (!jumps_.accept(t)) return adapter_.skipTimeJump();
			flushPending(t), noteTime(t);
		}
		if (stages_.observation(o)) return;
		if (const auto* imu = io::classCast<mrpt::obs::CObservationIMU>(*o))
			checks_.onImuMounting(imu->sensorPose);
		if (auto s = adapter_.fromObservation(*o)) route(*s);
	}

	void noteTime(double t)
	{
		first_time_ = std::min(first_time_, t);
		last_time_ = std::max(last_time_, t);
	}

	void flushPending(double t)
	{
		if (pending_.empty() || !std::isfinite(t)) return;
		std::vector<Sample> p;
		p.swap(pending_);
		for (auto& s : p)
		{
			std::visit([t](auto& x) { x.t = t; }, s);
			route(s);
		}
	}

	void route(const Sample& s)
	{
		if (sampleTime(s) == kUnknownTime) return pending_.push_back(s);
		if (!jumps_.accept(sampleTime(s))) return adapter_.skipTimeJump();
		noteTime(sampleTime(s));
		orderer_.push(s, release());
	}
};

PipelineRun::PipelineRun(const PipelineOptions& o, const Source& src)
    : impl_(std::make_unique<Impl>(o, src))
{
}
PipelineRun::~PipelineRun() = default;
void PipelineRun::handle(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw)
{
	impl_->handle(obj, raw);
}
void PipelineRun::finish()
{
	impl_->finish();
}
nlohmann::json PipelineRun::summary(double wall, const std::string& status,
                                    const std::string& error) const
{
	return impl_->summary(wall, status, error);
}
void PipelineRun::commitOutputs()
{
	impl_->commitOutputs();
}
bool PipelineRun::hasMotionSource() const
{
	return impl_->hasMotionSource();
}
double PipelineRun::lastTime() const
{
	return impl_->lastTime();
}
double PipelineRun::duration() const
{
	return impl_->duration();
}
std::size_t PipelineRun::wheelSamples() const
{
	return impl_->wheelSamples();
}
std::vector<std::string> PipelineRun::warnings() const
{
	return impl_->warnings();
}
const std::string& PipelineRun::fellBackTo() const
{
	return impl_->fellBackTo();
}

}  // namespace skidloc::pipeline
