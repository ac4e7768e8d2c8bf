#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** Adds `skidloc fit`: least-squares a1..a3 of eq. (10) from truth CSV files. */
void addFitCommand(CLI::App& app);
}  // namespace skidloc::app
