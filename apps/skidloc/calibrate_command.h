#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc calibrate`: Ŝ(γ), the wheel-radius scale and the effective track width
 *  learned from a rawlog (IMU and wheels, no ground truth), written as a robot.yaml. */
void addCalibrateCommand(CLI::App& app);
}  // namespace skidloc::app
