#pragma once
// Feeds the estimator, and falls back to one that needs no IMU when the data has none: an
// IMU-driven estimator is only started once an IMU sample arrives; if wheel data spans
// `decide_after` seconds first, the fallback estimator takes over (with a warning), replaying
// what was held back. Streaming: nothing is read twice.

#include <skidloc/estimation/estimator.h>
#include <skidloc/pipeline/observation_adapter.h>
#include <skidloc/pipeline/pipeline_config.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** An estimator of class `cls` initialised with c's robot and `params` (c's `scheme:`, when
 *  set, is its parameter `scheme`, checked like any other). Throws io::ConfigError naming the
 *  key (`estimator.params.*`). */
std::shared_ptr<Estimator> makeEstimator(const PipelineConfig& c, const std::string& cls,
                                         const mrpt::containers::yaml& params);

class EstimatorGate
{
public:
	using Factory = std::function<std::shared_ptr<Estimator>(const std::string&)>;
	using OnEstimate = std::function<void(const estimation::EstimatorState&)>;

	EstimatorGate(std::shared_ptr<Estimator> primary, std::string fallback_class, Factory factory,
	              double decide_after = 2.0);

	void feed(const Sample& s, const OnEstimate& out);
	/** At the end of the data: decide if still undecided. */
	void finish(const OnEstimate& out);

	const Estimator& estimator() const { return *active_; }
	/** The fallback's class name if it took over, else "". */
	const std::string& fellBackTo() const { return fell_back_to_; }
	std::size_t imuSamples() const { return n_imu_; }
	std::size_t wheelSamples() const { return n_wheels_; }
	std::size_t odometrySamples() const { return n_odom_; }

private:
	std::shared_ptr<Estimator> active_;
	std::string fallback_class_, fell_back_to_;
	Factory factory_;
	double decide_after_;
	bool decided_;
	std::vector<Sample> held_;
	std::size_t n_imu_ = 0, n_wheels_ = 0, n_odom_ = 0;

	void dispatch(const Sample& s, const OnEstimate& out);
	void fallBack(const OnEstimate& out);
};
}  // namespace skidloc::pipeline
