#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc sim`: scenario → rawlog with ground truth. */
void addSimCommand(CLI::App& app);
}  // namespace skidloc::app
