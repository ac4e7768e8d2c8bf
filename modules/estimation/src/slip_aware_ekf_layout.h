#pragma once
// Internal to SlipAwareEKF: where the robot parameters and model errors sit in the state
// vector of the 20-state filter (and of the 21-state one that also learns the IMU's mounting
// pitch, imu_pitch_std > 0), and the explicit instantiations of its member templates, which
// live in three source files.

#include <skidloc/estimation/ekf_core.h>

namespace skidloc::estimation
{
constexpr int kS0 = kX, kS1 = kX + 1, kWheelScale = kX + 2;  ///< online calibration
constexpr int kEx = kX + 3, kEy = kX + 4;                    ///< constraints' errors
constexpr int kStatesCalibrating = kX + 5;
constexpr int kImuPitch = kX + 5;  ///< the IMU's mounting pitch β, 21-state layout only
constexpr int kStatesMounting = kX + 6;

/** The 20- and 21-state layouts: the online calibration (S₀, S₁, wheel scale) and the
 *  constraints' model errors. */
template <class Core>
constexpr bool kCalibrating = Core::kParameters >= kStatesCalibrating - kX;
/** The 21-state layout: also the IMU's mounting pitch. */
template <class Core>
constexpr bool kMounting = Core::kParameters == kStatesMounting - kX;
}  // namespace skidloc::estimation

#define SKIDLOC_SLIP_AWARE_EKF_INSTANTIATE(F)              \
	F(estimation::EkfCore<9>)                              \
	F(estimation::EkfCore<15>)                             \
	F(estimation::EkfCore<estimation::kStatesCalibrating>) \
	F(estimation::EkfCore<estimation::kStatesMounting>)
