#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc eval`: trajectory, slip and S accuracy against ground truth. */
void addEvalCommand(CLI::App& app);
}  // namespace skidloc::app
