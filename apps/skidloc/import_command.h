#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** `skidloc import`: a real robot's recording (CSV, ROS 2 or ROS 1 bag) → rawlog + X.gt.tum. */
void addImportCommand(CLI::App& app);
}  // namespace skidloc::app
