#include "participant.h"

#include <skidloc/dds/sensor_io.h>
#include <skidloc/dds/topic_echo.h>

#include <geometry_msgsPubSubTypes.h>
#include <nav_msgsPubSubTypes.h>
#include <skidloc_msgsPubSubTypes.h>

#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace skidloc::dds
{
namespace
{
using nlohmann::json;

template <class P>
json point(const P& p)
{
	return {p.x(), p.y(), p.z()};
}
template <class Q>
json quat(const Q& q)
{
	return {q.x(), q.y(), q.z(), q.w()};
}

json toJson(const nav_msgs::msg::dds_::Odometry_& m)
{
	const auto& p = m.pose().pose();
	const auto& t = m.twist().twist();
	std::vector<double> cov(m.pose().covariance().begin(), m.pose().covariance().end());
	return {{"stamp", fromTime(m.header().stamp())}, {"frame_id", m.header().frame_id()},
	        {"child_frame_id", m.child_frame_id()},  {"position", point(p.position())},
	        {"orientation", quat(p.orientation())},  {"pose_covariance", cov},
	        {"linear", point(t.linear())},           {"angular", point(t.angular())}};
}
json toJson(const geometry_msgs::msg::dds_::PoseStamped_& m)
{
	return {{"stamp", fromTime(m.header().stamp())},
	        {"frame_id", m.header().frame_id()},
	        {"position", point(m.pose().position())},
	        {"orientation", quat(m.pose().orientation())}};
}
json toJson(const skidloc_msgs::msg::dds_::SlideAlert_& m)
{
	return {{"stamp", fromTime(m.header().stamp())},
	        {"robot_id", m.robot_id()},
	        {"active", m.active()},
	        {"cause", m.cause()},
	        {"kind", m.kind()},
	        {"severity", m.severity()},
	        {"start", fromTime(m.start())},
	        {"end", m.active() ? json(nullptr) : json(fromTime(m.end()))},
	        {"peak_S", m.peak_s()},
	        {"peak_residual", m.peak_residual()},
	        {"max_slip", m.max_slip()},
	        {"position", point(m.position())}};
}

json toJson(const skidloc_msgs::msg::dds_::Calibration_& m)
{
	return {{"stamp", fromTime(m.header().stamp())},
	        {"robot_id", m.robot_id()},
	        {"s0", m.s0()},
	        {"s1", m.s1()},
	        {"wheel_scale", m.wheel_scale()},
	        {"s0_std", m.s0_std()},
	        {"s1_std", m.s1_std()},
	        {"wheel_scale_std", m.wheel_scale_std()},
	        {"effective_track_width", m.effective_track_width()},
	        {"effective_track_width_std", m.effective_track_width_std()}};
}

template <class Msg>
struct EchoListener : fdds::DataReaderListener
{
	std::function<void(const json&)> out;
	std::string topic;
	void on_data_available(fdds::DataReader* r) override
	{
		Msg m;
		fdds::SampleInfo info;
		while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
		{
			if (!info.valid_data) continue;
			json j = toJson(m);
			j["topic"] = topic;
			j["received_ns"] = monotonicNs();
			out(j);
		}
	}
};
}  // namespace

class TopicEcho::Impl
{
public:
	Impl(const DdsOptions& o, const std::string& topic, std::function<void(const json&)> cb)
	{
		if (topic == "odom")
			listener_ =
			    make<nav_msgs::msg::dds_::Odometry_, nav_msgs::msg::dds_::Odometry_PubSubType>(
			        o, o.topic_odom, TopicKind::Stream, cb);
		else if (topic == "pose")
			listener_ = make<geometry_msgs::msg::dds_::PoseStamped_,
			                 geometry_msgs::msg::dds_::PoseStamped_PubSubType>(
			    o, o.topic_pose, TopicKind::Stream, cb);
		else if (topic == "alerts")
			listener_ = make<skidloc_msgs::msg::dds_::SlideAlert_,
			                 skidloc_msgs::msg::dds_::SlideAlert_PubSubType>(o, o.topic_alert,
			                                                                 TopicKind::Alert, cb);
		else if (topic == "calibration")
			listener_ = make<skidloc_msgs::msg::dds_::Calibration_,
			                 skidloc_msgs::msg::dds_::Calibration_PubSubType>(
			    o, o.topic_calibration, TopicKind::Alert, cb);
		else
			throw std::invalid_argument("unknown topic '" + topic +
			                            "' (odom, pose, alerts or calibration)");
	}
	~Impl()
	{
		if (reader_) reader_->set_listener(nullptr);
		participant_.reset();  // before the listener it points to
	}

private:
	std::unique_ptr<fdds::DataReaderListener> listener_;
	std::unique_ptr<Participant> participant_;
	fdds::DataReader* reader_ = nullptr;

	template <class Msg, class PubSub>
	std::unique_ptr<fdds::DataReaderListener> make(const DdsOptions& o, const std::string& name,
	                                               TopicKind k, std::function<void(const json&)> cb)
	{
		auto l = std::make_unique<EchoListener<Msg>>();
		l->out = std::move(cb);
		l->topic = name;
		participant_ = std::make_unique<Participant>(o);
		reader_ = participant_->reader(participant_->topic<PubSub>(name), k, l.get());
		return l;
	}
};

TopicEcho::TopicEcho(const DdsOptions& o, const std::string& topic,
                     std::function<void(const json&)> cb)
    : impl_(std::make_unique<Impl>(o, topic, std::move(cb)))
{
}
TopicEcho::~TopicEcho() = default;

namespace
{
struct DiscoveryListener : fdds::DomainParticipantListener
{
	std::mutex m;
	std::set<std::tuple<std::string, std::string, std::string>> seen;
	void on_publisher_discovery(fdds::DomainParticipant*,
	                            eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override
	{
		std::lock_guard<std::mutex> l(m);
		seen.emplace(info.info.topicName().to_string(), info.info.typeName().to_string(), "writer");
	}
	void on_subscriber_discovery(fdds::DomainParticipant*,
	                             eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override
	{
		std::lock_guard<std::mutex> l(m);
		seen.emplace(info.info.topicName().to_string(), info.info.typeName().to_string(), "reader");
	}
};
}  // namespace

std::vector<DiscoveredEndpoint> discoverEndpoints(const DdsOptions& o, double seconds)
{
	DiscoveryListener listener;
	std::vector<DiscoveredEndpoint> out;
	{
		Participant p(o, &listener);
		std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
		p.get()->set_listener(nullptr);
	}
	for (const auto& [t, ty, k] : listener.seen) out.push_back({t, ty, k});
	return out;
}

}  // namespace skidloc::dds
