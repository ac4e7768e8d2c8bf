#pragma once
// Plots through Debian's gnuplot (headless PNG output): skidloc writes the data and a
// script, gnuplot draws.

#include <string>

namespace skidloc::io
{
/** Runs gnuplot on `script` (which should `set output` itself). Throws std::runtime_error
 *  when gnuplot is missing (hint: the Debian package gnuplot-nox) or fails. */
void runGnuplot(const std::string& script);
/** The same for a script that plots the temporary file `data`, removed afterwards, whether
 *  gnuplot succeeded or not. */
void runGnuplot(const std::string& script, const std::string& data);

/** Quotes a path for a gnuplot string literal. */
std::string gnuplotQuote(const std::string& path);
}  // namespace skidloc::io
