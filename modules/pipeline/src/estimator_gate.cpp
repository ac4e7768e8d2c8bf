#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/pipeline/estimator_gate.h>
#include <skidloc/pipeline/time_orderer.h>

namespace skidloc::pipeline
{
std::shared_ptr<Estimator> makeEstimator(const PipelineConfig& c, const std::string& cls,
                                         const mrpt::containers::yaml& params)
{
	auto est = estimation::createEstimator(cls);
	// `scheme:` (the config's top level, or --scheme) is the estimator's parameter `scheme`,
	// checked like any other: an estimator without one says so.
	mrpt::containers::yaml with_scheme = params;
	if (c.scheme) with_scheme["scheme"] = *c.scheme;
	io::YamlSection p(with_scheme, c.file, "estimator.params");
	est->initialize(c.robot, p);
	return est;
}

EstimatorGate::EstimatorGate(std::shared_ptr<Estimator> primary, std::string fallback_class,
                             Factory factory, double decide_after)
    : active_(std::move(primary)),
      fallback_class_(std::move(fallback_class)),
      factory_(std::move(factory)),
      decide_after_(decide_after),
      decided_(!active_->needsImu())
{
}

void EstimatorGate::dispatch(const Sample& s, const OnEstimate& out)
{
	bool fresh = false;
	if (auto* imu = std::get_if<estimation::ImuSample>(&s))
		++n_imu_, fresh = active_->onImu(*imu);
	else if (auto* w = std::get_if<estimation::WheelSpeedSample>(&s))
		++n_wheels_, fresh = active_->onWheelSpeeds(*w);
	else if (auto* d = std::get_if<estimation::OdometryIncrementSample>(&s))
		++n_odom_, fresh = active_->onOdometryIncrement(*d);
	if (fresh) out(active_->state());
}

void EstimatorGate::fallBack(const OnEstimate& out)
{
	fell_back_to_ = fallback_class_;
	active_ = factory_(fallback_class_);
	decided_ = true;
	std::vector<Sample> held;
	held.swap(held_);
	for (const auto& s : held) dispatch(s, out);
}

void EstimatorGate::feed(const Sample& s, const OnEstimate& out)
{
	if (decided_) return dispatch(s, out);
	if (std::holds_alternative<estimation::ImuSample>(s))
	{
		decided_ = true;  // the IMU is there: the primary estimator runs
		std::vector<Sample> held;
		held.swap(held_);
		for (const auto& h : held) dispatch(h, out);
		return dispatch(s, out);
	}
	held_.push_back(s);
	if (sampleTime(held_.back()) - sampleTime(held_.front()) > decide_after_) fallBack(out);
}

void EstimatorGate::finish(const OnEstimate& out)
{
	if (!decided_ && !held_.empty()) fallBack(out);
}
}  // namespace skidloc::pipeline
