#pragma once
// Where skidloc's data files (config/: skidloc.yaml, robot.yaml, scenarios/, dds/, mrpt/) are
// found at run time, so that no source-tree path is compiled into a program or library.
// The data folder is the first of:
//  1. $SKIDLOC_DATA_DIR, when set and not empty: a folder holding config/ (nothing else is
//     tried, so a wrong value is an error, not a silent fallback);
//  2. <dir>/../share/skidloc, for the folder of the running executable (/proc/self/exe), then
//     for that of libskidloc_io.so (dladdr): the installed layout bin/, lib/, share/skidloc/;
//  3. the source folder named in <dir>/../skidloc_build_tree.txt, for the same two folders:
//     CMake writes that file into the build folder (never installed), so programs run from
//     build/bin, build/tests or build/lib use the source tree's config/.

#include <filesystem>
#include <string>

namespace skidloc::io
{
/** The data folder (it holds config/). Throws ConfigError naming what was tried and
 *  SKIDLOC_DATA_DIR when there is none. */
std::filesystem::path dataDir();

/** dataDir() / `relative` (e.g. "config/skidloc.yaml"), which must exist. Throws ConfigError
 *  naming the file, the data folder and SKIDLOC_DATA_DIR otherwise. */
std::string findDataFile(const std::string& relative);
}  // namespace skidloc::io
