#pragma once
// The floor of skidloc's DDS path, for the latency benchmark (scripts/bench_dds_latency.sh):
// subscribes to sensor_msgs/Imu and publishes one geometry_msgs/PoseStamped per sample, with
// the sample's stamp, and nothing else: the same participant profile, topics and QoS as
// `skidloc live`, without the pipeline. What this takes from `play` to `echo` is what the
// machine's DDS transport and scheduler cost; skidloc's latency is compared against it.

#include <skidloc/dds/dds_options.h>

#include <atomic>
#include <cstddef>

namespace skidloc::dds
{
/** Relays until `stop` is true, or `idle_exit` seconds (> 0) after the last sample; returns
 *  the number of poses published. Throws std::runtime_error naming a bad profile. */
std::size_t runBareRelay(const DdsOptions& o, const std::atomic<bool>& stop, double idle_exit);
}  // namespace skidloc::dds
