#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc stability`: a_I and the minimum stable turning radius of eq. (31). */
void addStabilityCommand(CLI::App& app);
}  // namespace skidloc::app
