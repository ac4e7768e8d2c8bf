#include "participant.h"

#include <skidloc/dds/bare_relay.h>

#include <geometry_msgsPubSubTypes.h>
#include <sensor_msgsPubSubTypes.h>

#include <chrono>
#include <thread>

namespace skidloc::dds
{
namespace
{
using Clock = std::chrono::steady_clock;

/** Republishes on the DDS thread that delivers the sample, as `live` handles it. */
struct Relay : fdds::DataReaderListener
{
	fdds::DataWriter* writer = nullptr;
	std::atomic<std::size_t> published{0};
	std::atomic<Clock::rep> last_sample{0};
	sensor_msgs::msg::dds_::Imu_ imu;
	geometry_msgs::msg::dds_::PoseStamped_ pose;

	void on_data_available(fdds::DataReader* r) override
	{
		fdds::SampleInfo info;
		while (r->take_next_sample(&imu, &info) == ReturnCode_t::RETCODE_OK)
		{
			if (!info.valid_data) continue;
			last_sample = Clock::now().time_since_epoch().count();
			pose.header().stamp() = imu.header().stamp();
			pose.pose().orientation().w(1.0);
			writer->write(&pose);
			++published;
		}
	}
};
}  // namespace

std::size_t runBareRelay(const DdsOptions& o, const std::atomic<bool>& stop, double idle_exit)
{
	Relay relay;
	Participant p(o);
	relay.pose.header().frame_id(o.odom_frame);
	relay.writer = p.writer(p.topic<geometry_msgs::msg::dds_::PoseStamped_PubSubType>(o.topic_pose),
	                        TopicKind::Stream);
	auto* reader = p.reader(p.topic<sensor_msgs::msg::dds_::Imu_PubSubType>(o.topic_imu),
	                        TopicKind::Sensor, &relay);
	while (!stop.load())
	{
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
		const auto last = relay.last_sample.load();
		if (idle_exit > 0 && last &&
		    Clock::now() - Clock::time_point(Clock::duration(last)) >
		        std::chrono::duration<double>(idle_exit))
			break;
	}
	reader->set_listener(nullptr);  // no more callbacks into `relay` from here on
	return relay.published;
}
}  // namespace skidloc::dds
