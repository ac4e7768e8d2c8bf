#pragma once
// Fast fixed-precision number formatting for the per-sample output files (std::to_chars:
// no locale, no allocation), so writing estimates does not dominate a replay.

#include <cstddef>
#include <string>

namespace skidloc::io
{
/** The most characters writeFixed / writeScientific write (a fixed 1e308 with 9 decimals). */
constexpr std::size_t kMaxNumberChars = 330;

/** Writes `v` with `precision` (0 to 9 on the fast path) digits after the point at `out`
 *  ("nan", "inf" for non-finite), at most kMaxNumberChars characters; returns the end. */
char* writeFixed(char* out, double v, int precision);
/** Writes `v` in scientific notation with `precision` digits; as writeFixed. */
char* writeScientific(char* out, double v, int precision);

/** Appends `v` with `precision` digits after the point ("nan", "inf" for non-finite). */
void appendFixed(std::string& out, double v, int precision);
/** Appends `v` in scientific notation with `precision` digits. */
void appendScientific(std::string& out, double v, int precision);
}  // namespace skidloc::io
