#pragma once
// The run's stages by role (stage.h), and the plumbing that is the run's, not theirs: the
// order of the calls (every monitor before any sink, each role in list order), the hand-over
// of the monitors' alerts to the sinks, the naming of a stage's error, and the rule that a
// stage that failed is not called again but for commit().

#include <skidloc/pipeline/source.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace skidloc::pipeline
{
class StageList
{
public:
	/** Adds a stage with something to do (not idle()) to the lists of the roles it plays.
	 *  Throws std::invalid_argument for a stage of no role. */
	void add(std::shared_ptr<Stage> st);
	/** It is an ObservationFilter, an EstimateMonitor or a Sink. */
	static bool playsARole(const Stage& st);

	void input(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw);
	/** The filters in order: true when one took it. */
	bool observation(const mrpt::obs::CObservation::Ptr& o);
	void wheels(const estimation::WheelSpeedSample& w);
	/** The monitors, their alerts to the sinks, then the estimate with their notes to the
	 *  sinks. Nothing once a stage has failed. */
	void estimate(const estimation::EstimatorState& st);
	/** The monitors' last alerts, then every sink's finish(), once; each is finished even when
	 *  one before it failed, and the first error is thrown after. */
	void finish();
	/** Every sink's commit(), in order; the first error is thrown after the others'. */
	void commit();
	/** summary.json's `stages`, then each stage's part. */
	void report(nlohmann::json& s) const;

	/** What a stage's failure throws: one line, naming the stage unless the error is an
	 *  io::OutputError, InputError or ConfigError (which names its file or key already). */
	struct StageError : std::runtime_error
	{
		using std::runtime_error::runtime_error;
	};

private:
	template <class Role>
	using Cast = std::pair<const Stage*, Role*>;
	std::vector<std::shared_ptr<Stage>> stages_;  ///< in list order
	std::vector<Cast<ObservationFilter>> filters_;
	std::vector<Cast<EstimateMonitor>> monitors_;
	std::vector<Cast<Sink>> sinks_;
	std::vector<AlertEvent> alerts_;  ///< the current estimate's (kept: no allocation each time)
	const Stage* failed_ = nullptr;   ///< the stage that stopped the run, if one did
	bool finished_ = false;

	void handAlert(const AlertEvent& a);
	/** Runs `f` of a stage unless it failed before; what it throws becomes a StageError. */
	template <class F>
	void guarded(const Stage& st, F&& f);
};
}  // namespace skidloc::pipeline
