// The baselines: SlipAwareEKF with its `constraints` fixed, by composition.

#include <skidloc/estimation/slip_aware_ekf.h>

IMPLEMENTS_MRPT_OBJECT(ImuStrapdown, skidloc::Estimator, skidloc)
IMPLEMENTS_MRPT_OBJECT(ConventionalEKF, skidloc::Estimator, skidloc)

namespace skidloc
{
void FixedConstraintsEKF::initialize(const io::RobotConfig& robot, io::YamlSection& params)
{
	if (params.has("constraints"))
		params.fail("constraints", std::string("is fixed by ") + GetRuntimeClass()->className +
		                               " (" + constraints_ + ")");
	auto fixed = params.with("constraints", constraints_);
	ekf_.initialize(robot, fixed);
}
}  // namespace skidloc
