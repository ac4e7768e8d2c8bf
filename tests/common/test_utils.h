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

/** The ATE RMSE [m] of the TUM trajectory `est` against the TUM ground truth `gt`, as
 *  `exe eval --json` reports it (3-D, no alignment); a failed eval is a test failure. */
double ateRmse(const std::string& exe, const std::string& gt, const std::filesystem::path& est);

/** How much slower than a normal build this one runs (`SKIDLOC_TEST_TIME_SCALE`, ≥ 1; 1 when
 *  unset): scripts/sanitize.sh sets it for the ThreadSanitizer build, whose programs run
 *  5–15× slower, so that a test timing processes against each other stretches its times. */
double timeScale();
/** `seconds` × timeScale(), as a command-line number. */
std::string scaledSeconds(double seconds);

}  // namespace skidloc::test
