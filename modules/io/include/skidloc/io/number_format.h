#pragma once
// Fast fixed-precision number formatting for the per-sample output files (std::to_chars:
// no locale, no allocation), so writing estimates does not dominate a replay.

#include <string>

namespace skidloc::io
{
/** Appends `v` with `precision` digits after the point ("nan", "inf" for non-finite). */
void appendFixed(std::string& out, double v, int precision);
/** Appends `v` in scientific notation with `precision` digits. */
void appendScientific(std::string& out, double v, int precision);
}  // namespace skidloc::io
