#pragma once
#include <atomic>

namespace skidloc::app
{
/** True once SIGINT or SIGTERM arrived; long-running commands finish and flush their
 *  outputs when they see it. */
const std::atomic<bool>& stopRequested();
void installStopHandlers();

/** Thrown by a subcommand's callback to leave main() with an exit code. */
struct ExitCode
{
	int code;
};
}  // namespace skidloc::app
