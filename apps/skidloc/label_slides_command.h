#pragma once
#include <CLI/CLI.hpp>

namespace skidloc::app
{
/** `skidloc label-slides`: slides labelled from a reference trajectory (X.slides.json). */
void addLabelSlidesCommand(CLI::App& app);
}  // namespace skidloc::app
