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

// Installed before any library's initialisers run (the executable's preinit array comes
// first): loading MRPT, Fast DDS and OctoMap takes a while, and a SIGINT then would kill the
// process instead of stopping it cleanly.
extern "C" void skidlocInstallStopHandlersEarly(int, char**, char**)
{
	skidloc::app::installStopHandlers();
}
__attribute__((section(".preinit_array"),
               used)) static void (*const kInstallEarly)(int, char**,
                                                         char**) = skidlocInstallStopHandlersEarly;
