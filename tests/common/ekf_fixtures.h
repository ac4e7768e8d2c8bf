#pragma once
// EKF test fixtures: a state to linearise at, and a SlipAwareEKF from YAML parameters.

#include "test_robot.h"

#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/mrpt/register.h>

#include <cmath>
#include <memory>
#include <string>

namespace skidloc::test
{
/** A state away from every special value: moving, tilted, turned, biases non-zero. */
template <int N>
Eigen::Matrix<double, N, 1> someState()
{
	using namespace estimation;
	Eigen::Matrix<double, N, 1> x;
	for (int i = 0; i < N; ++i) x[i] = 0.1 * std::sin(1.7 * i + 0.3);
	x.template segment<3>(kV) << 0.6, -0.05, 0.01;
	x.template segment<3>(kTh) << 0.05, -0.08, 1.2;
	return x;
}

/** skidloc::SlipAwareEKF created by class name and initialised with `yaml` parameters. */
inline std::shared_ptr<SlipAwareEKF> makeEkf(const std::string& yaml,
                                             const io::RobotConfig& robot = testRobot())
{
	registerAllClasses_skidloc_mrpt();
	auto e = std::dynamic_pointer_cast<SlipAwareEKF>(
	    estimation::createEstimator("skidloc::SlipAwareEKF"));
	io::YamlSection p(mrpt::containers::yaml::FromText(yaml), "test.yaml", "estimator.params");
	e->initialize(robot, p);
	return e;
}
}  // namespace skidloc::test
