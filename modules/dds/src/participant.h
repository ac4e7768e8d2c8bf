#pragma once
// Internal to modules/dds: a DomainParticipant created from the loaded XML profile, the QoS of
// skidloc's topics, and clean deletion.

#include <skidloc/dds/dds_options.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cmath>
#include <map>
#include <string>

namespace skidloc::dds
{
namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

/** The QoS of skidloc's three kinds of topic. */
enum class TopicKind
{
	Stream,  ///< odometry, pose: reliable, volatile, keep-last 100
	Sensor,  ///< IMU, joint states: reliable, volatile, keep-last sensor_queue_depth
	Alert,   ///< slide alerts: reliable, transient-local, keep-last 1 per robot (key)
	Latched  ///< tf_static: reliable, transient-local, keep-last 1
};

class Participant
{
public:
	/** Loads opt.profile_file explicitly and creates the participant of its profile. Throws
	 *  std::runtime_error naming the file when it is missing, does not parse, or lacks the
	 *  participant profile. */
	explicit Participant(const DdsOptions& opt,
	                     fdds::DomainParticipantListener* listener = nullptr);
	~Participant();
	Participant(const Participant&) = delete;
	Participant& operator=(const Participant&) = delete;

	/** The topic `name` of the generated type `PubSubType` (registered once). */
	template <class PubSubType>
	fdds::Topic* topic(const std::string& name)
	{
		fdds::TypeSupport type(new PubSubType());
		return topic(name, type);
	}
	fdds::DataWriter* writer(fdds::Topic* t, TopicKind k, fdds::DataWriterListener* l = nullptr);
	fdds::DataReader* reader(fdds::Topic* t, TopicKind k, fdds::DataReaderListener* l = nullptr);
	fdds::DomainParticipant* get() const { return participant_; }
	const DdsOptions& options() const { return opt_; }

private:
	DdsOptions opt_;
	fdds::DomainParticipant* participant_ = nullptr;
	fdds::Publisher* publisher_ = nullptr;
	fdds::Subscriber* subscriber_ = nullptr;
	std::map<std::string, fdds::Topic*> topics_;

	fdds::Topic* topic(const std::string& name, fdds::TypeSupport& type);
};

/** Seconds since the epoch ↔ builtin_interfaces/Time. */
template <class Time>
void toTime(double t, Time& out)
{
	const double s = std::floor(t);
	long long ns = std::llround((t - s) * 1e9);
	long long sec = static_cast<long long>(s);
	if (ns >= 1000000000LL) ++sec, ns -= 1000000000LL;
	out.sec(static_cast<int32_t>(sec));
	out.nanosec(static_cast<uint32_t>(ns));
}
template <class Time>
double fromTime(const Time& t)
{
	return double(t.sec()) + 1e-9 * double(t.nanosec());
}

}  // namespace skidloc::dds
