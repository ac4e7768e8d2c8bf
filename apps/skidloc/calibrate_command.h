#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc calibrate`: Ŝ(γ) and the wheel-radius scale learned from a rawlog (IMU and
 *  wheels, no ground truth), written as a robot.yaml. */
void addCalibrateCommand(CLI::App& app);
}  // namespace skidloc::app
