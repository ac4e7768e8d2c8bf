#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc eval-map`: occupied-voxel precision and recall of maps against a scenario's
 *  world. */
void addEvalMapCommand(CLI::App& app);
}  // namespace skidloc::app
