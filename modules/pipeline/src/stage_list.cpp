#include <skidloc/io/errors.h>
#include <skidloc/pipeline/stage_list.h>

#include <exception>
#include <filesystem>

namespace skidloc::pipeline
{
namespace
{
/** Errors whose message names their file or key already: skidloc's own, and the standard
 *  library's file system errors (which carry the path). */
bool namesItsSource(const std::exception& e)
{
	return dynamic_cast<const io::OutputError*>(&e) || dynamic_cast<const io::InputError*>(&e) ||
	       dynamic_cast<const io::ConfigError*>(&e) ||
	       dynamic_cast<const std::filesystem::filesystem_error*>(&e);
}
/** Runs each call, keeping the first exception to throw once all have run. */
class FirstError
{
public:
	template <class F>
	void run(F&& f)
	{
		try
		{
			f();
		}
		catch (...)
		{
			if (!first_) first_ = std::current_exception();
		}
	}
	void rethrow() const
	{
		if (first_) std::rethrow_exception(first_);
	}

private:
	std::exception_ptr first_;
};
}  // namespace

template <class F>
void StageList::guarded(const Stage& st, F&& f)
{
	if (failed_ == &st) return;
	try
	{
		f();
	}
	catch (const StageError&)
	{
		throw;  // of a stage that `f` called (an alert handed on): it names that one
	}
	catch (const std::exception& e)
	{
		if (!failed_) failed_ = &st;
		throw StageError(namesItsSource(e) ? io::oneLine(e)
		                                   : "stage '" + st.name() + "': " + io::oneLine(e));
	}
}

bool StageList::playsARole(const Stage& st)
{
	return dynamic_cast<const ObservationFilter*>(&st) ||
	       dynamic_cast<const EstimateMonitor*>(&st) || dynamic_cast<const Sink*>(&st);
}

void StageList::add(std::shared_ptr<Stage> st)
{
	if (st->idle()) return;
	auto* f = dynamic_cast<ObservationFilter*>(st.get());
	auto* m = dynamic_cast<EstimateMonitor*>(st.get());
	auto* k = dynamic_cast<Sink*>(st.get());
	if (!f && !m && !k)
		throw std::invalid_argument("stage '" + st->name() +
		                            "' is none of ObservationFilter, EstimateMonitor, Sink "
		                            "(skidloc/pipeline/stage.h)");
	if (f) filters_.emplace_back(st.get(), f);
	if (m) monitors_.emplace_back(st.get(), m);
	if (k) sinks_.emplace_back(st.get(), k);
	stages_.push_back(std::move(st));
}

void StageList::input(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw)
{
	for (const auto& [st, sink] : sinks_)
		guarded(*st, [&, sink = sink] { sink->onInput(obj, raw); });
}

bool StageList::observation(const mrpt::obs::CObservation::Ptr& o)
{
	for (const auto& [st, f] : filters_)
	{
		bool taken = false;
		guarded(*st, [&, f = f] { taken = f->take(o); });
		if (taken) return true;
	}
	return false;
}

void StageList::wheels(const estimation::WheelSpeedSample& w)
{
	for (const auto& [st, m] : monitors_) guarded(*st, [&, m = m] { m->checkWheels(w); });
	for (const auto& [st, sink] : sinks_) guarded(*st, [&, sink = sink] { sink->onWheels(w); });
}

void StageList::estimate(const estimation::EstimatorState& state)
{
	if (failed_) return;  // the run has stopped: nothing after the failed estimate
	EstimateNotes notes;
	alerts_.clear();
	for (const auto& [st, m] : monitors_)
		guarded(*st,
		        [&, m = m]
		        {
			        MonitorReport r = m->check(state);
			        notes.sliding = notes.sliding || r.sliding;
			        alerts_.insert(alerts_.end(), r.alerts.begin(), r.alerts.end());
		        });
	for (const auto& a : alerts_) handAlert(a);
	for (const auto& [st, sink] : sinks_)
		guarded(*st, [&, sink = sink] { sink->onEstimate(state, notes); });
}

void StageList::handAlert(const AlertEvent& a)
{
	for (const auto& [st, sink] : sinks_) guarded(*st, [&, sink = sink] { sink->onAlert(a); });
}

void StageList::finish()
{
	if (finished_) return;
	finished_ = true;
	FirstError first;
	for (const auto& [st, m] : monitors_)
		first.run(
		    [&, st = st, m = m]
		    {
			    guarded(*st,
			            [&]
			            {
				            for (const auto& a : m->closeAll()) handAlert(a);
			            });
		    });
	for (const auto& [st, sink] : sinks_)
		first.run([&, st = st, sink = sink] { guarded(*st, [&] { sink->finish(); }); });
	first.rethrow();
}

void StageList::commit()
{
	FirstError first;
	for (const auto& [st, sink] : sinks_) first.run([&, sink = sink] { sink->commit(); });
	first.rethrow();
}

void StageList::report(nlohmann::json& s) const
{
	// What ran after the estimator, in order: a `pipeline:` list may leave stages out.
	s["stages"] = nlohmann::json::array();
	for (const auto& st : stages_) s["stages"].push_back(st->name());
	for (const auto& st : stages_) st->addToSummary(s);
}
}  // namespace skidloc::pipeline
