#pragma once
// Loading plug-in libraries that register more mrpt-rtti classes (estimators, observations).

#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** Registers skidloc's own classes and MRPT's, then dlopen()s each library. Throws
 *  std::runtime_error naming the library that failed to load and why. */
void loadPlugins(const std::vector<std::string>& libraries);

/** Splits "a.so,b.so" into its parts (empty parts dropped). */
std::vector<std::string> splitList(const std::string& comma_separated);

}  // namespace skidloc::pipeline
