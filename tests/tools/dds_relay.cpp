// The bare Fast DDS relay of the latency benchmark (skidloc/dds/bare_relay.h):
//   dds_relay [--idle-exit S] [--dds-profile FILE]
// rt/imu/data in, one rt/skidloc/pose per sample out, loopback profile and $ROS_DOMAIN_ID as
// skidloc's commands; stops on SIGINT/SIGTERM or S seconds after the last sample.

#include <skidloc/dds/bare_relay.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
std::atomic<bool> g_stop{false};
void onSignal(int)
{
	g_stop = true;
}
}  // namespace

int main(int argc, char** argv)
{
	skidloc::dds::DdsOptions o;
	o.profile_file = skidloc::dds::defaultProfilePath();
	double idle_exit = 0;
	for (int i = 1; i < argc; ++i)
	{
		const bool has_value = i + 1 < argc;
		if (!std::strcmp(argv[i], "--idle-exit") && has_value)
			idle_exit = std::atof(argv[++i]);
		else if (!std::strcmp(argv[i], "--dds-profile") && has_value)
			o.profile_file = argv[++i];
		else
		{
			std::cerr << "dds_relay: unknown argument '" << argv[i]
			          << "' (--idle-exit S, --dds-profile FILE)\n";
			return 2;
		}
	}
	std::signal(SIGINT, onSignal);
	std::signal(SIGTERM, onSignal);
	try
	{
		const auto n = skidloc::dds::runBareRelay(o, g_stop, idle_exit);
		std::cerr << "[dds_relay] " << n << " poses published\n";
	}
	catch (const std::exception& e)
	{
		std::cerr << "dds_relay: error: " << e.what() << "\n";
		return 1;
	}
	return 0;
}
