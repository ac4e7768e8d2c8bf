#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc replay` to the app; its callback runs the replay. */
void addReplayCommand(CLI::App& app);
}  // namespace skidloc::app
