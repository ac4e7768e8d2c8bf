#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** `skidloc geometry`: the effective track width and wheel radius a drive's data imply. */
void addGeometryCommand(CLI::App& app);
}  // namespace skidloc::app
