#pragma once
// The estimator interface. Estimators are mrpt-rtti classes created by class name from YAML
// (`estimator: {class_name: skidloc::WheelOdometry}`), so a library loaded with --plugins can
// add one without touching skidloc.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/yaml_section.h>

#include <mrpt/rtti/CObject.h>
#include <mrpt/system/COutputLogger.h>

#include <map>
#include <string>

namespace skidloc
{
class Estimator : public mrpt::rtti::CObject, public mrpt::system::COutputLogger
{
	DEFINE_VIRTUAL_MRPT_OBJECT(Estimator)

public:
	Estimator() : mrpt::system::COutputLogger("skidloc::Estimator") {}
	~Estimator() override = default;

	/** Reads the estimator's own `params` map (validated: unknown keys are errors) and the
	 *  robot description. Called once, before any sample. */
	virtual void initialize(const io::RobotConfig& robot, io::YamlSection& params) = 0;

	/** Whether the estimator needs IMU samples to work at all. */
	virtual bool needsImu() const { return false; }

	/** Each returns true when the sample produced a new estimate (to be written out). */
	virtual bool onImu(const estimation::ImuSample&) { return false; }
	virtual bool onWheelSpeeds(const estimation::WheelSpeedSample&) { return false; }
	virtual bool onOdometryIncrement(const estimation::OdometryIncrementSample&) { return false; }

	/** The current estimate. */
	virtual estimation::EstimatorState state() const = 0;

	/** Counts of what the estimator had to handle (skipped samples, gaps, resets), for
	 *  summary.json. */
	virtual std::map<std::string, std::size_t> events() const { return {}; }
};

}  // namespace skidloc
