#pragma once
// `skidloc run`: the run one config file describes, its `source:` included.

#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc run` to the app. */
void addRunCommand(CLI::App& app);
}  // namespace skidloc::app
