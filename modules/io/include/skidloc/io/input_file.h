#pragma once
// Input files are regular files: a FIFO or a device (`/dev/zero`) would block or never end,
// and a whole-file read is bounded, so that no input can hang a command or flood its memory.

#include <cstdint>
#include <string>

namespace skidloc::io
{
/** Throws InputError "PATH: WHAT ..." unless `path` names a regular file (following links). */
void requireRegularFile(const std::string& path, const std::string& what);

/** The whole of a regular file of at most `max_bytes`; throws InputError naming it otherwise. */
std::string readWholeFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes);

/** What a text input (config, trajectory, CSV, JSON) may hold at most [bytes]. */
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t(1) << 30;
constexpr std::uintmax_t kMaxConfigFileBytes = std::uintmax_t(16) << 20;
}  // namespace skidloc::io
