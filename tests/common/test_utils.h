#pragma once
// Helpers shared by the tests: temporary folders, running commands, writing rawlogs.

#include <mrpt/serialization/CSerializable.h>

#include <filesystem>
#include <string>
#include <vector>

namespace skidloc::test
{
/** A fresh folder under the system temp dir, unique per process and name; removed when the
 *  process exits with every test passed (SKIDLOC_KEEP_TEST_DIRS=1 keeps it). */
std::filesystem::path freshDir(const std::string& name);

struct CommandResult
{
	int exit_code = -1;
	std::string output;  ///< stdout and stderr together
	std::string err;     ///< stderr alone
};
/** Runs `cmd` through /bin/sh. */
CommandResult run(const std::string& cmd);

/** Writes the objects as a rawlog (observations-only or actions/SF, whatever is given). */
void writeRawlog(const std::string& path,
                 const std::vector<mrpt::serialization::CSerializable::Ptr>& objs,
                 bool gzip = false);

std::string slurp(const std::filesystem::path& p);
std::string quote(const std::string& s);

}  // namespace skidloc::test
