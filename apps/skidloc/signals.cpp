#include "signals.h"

#include <csignal>

namespace skidloc::app
{
namespace
{
std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int)
{
	g_stop.store(true);
}
}  // namespace

const std::atomic<bool>& stopRequested()
{
	return g_stop;
}

void installStopHandlers()
{
	struct sigaction sa = {};
	sa.sa_handler = onStopSignal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, nullptr);
	sigaction(SIGTERM, &sa, nullptr);
}
}  // namespace skidloc::app
