#pragma once
// `skidloc echo`: skidloc's output topics as JSON lines, and what a participant discovers.

#include <skidloc/dds/dds_options.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::dds
{
class TopicEcho
{
public:
	/** `topic`: "odom", "pose" or "alerts". `on_sample` gets one JSON object per sample
	 *  (its fields, "stamp" in seconds and "received_ns" on the monotonic clock), on a Fast
	 *  DDS thread. Throws std::invalid_argument for another topic name. */
	TopicEcho(const DdsOptions& o, const std::string& topic,
	          std::function<void(const nlohmann::json&)> on_sample);
	~TopicEcho();

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};

struct DiscoveredEndpoint
{
	std::string topic, type, kind;  ///< kind: "writer" or "reader"
};

/** The endpoints other participants announce within `seconds` (topic and type names as they
 *  are on the wire). */
std::vector<DiscoveredEndpoint> discoverEndpoints(const DdsOptions& o, double seconds);

}  // namespace skidloc::dds
