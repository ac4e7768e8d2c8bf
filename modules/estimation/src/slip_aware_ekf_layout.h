#pragma once
// Internal to SlipAwareEKF: where the robot parameters and model errors sit in the 20-state
// vector, and the explicit instantiations of its member templates, which live in three
// source files.

#include <skidloc/estimation/ekf_core.h>

namespace skidloc::estimation
{
constexpr int kS0 = kX, kS1 = kX + 1, kWheelScale = kX + 2;  ///< online calibration
constexpr int kEx = kX + 3, kEy = kX + 4;                    ///< constraints' errors
constexpr int kStatesRobust = kX + 5;

template <class Core>
constexpr bool kRobust = Core::kParameters == kStatesRobust - kX;
}  // namespace skidloc::estimation

#define SKIDLOC_SLIP_AWARE_EKF_INSTANTIATE(F) \
	F(estimation::EkfCore<9>)                 \
	F(estimation::EkfCore<15>)                \
	F(estimation::EkfCore<estimation::kStatesRobust>)
