#include "participant.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace skidloc::dds
{

Participant::Participant(const DdsOptions& opt, fdds::DomainParticipantListener* listener)
    : opt_(opt)
{
	if (opt_.profile_file.empty()) opt_.profile_file = defaultProfilePath();
	// Only the profile given: never a DEFAULT_FASTDDS_PROFILES.xml that happens to lie in the
	// working folder.
	::setenv("SKIP_DEFAULT_XML_FILE", "1", 0);
	auto* factory = fdds::DomainParticipantFactory::get_instance();
	if (!std::filesystem::is_regular_file(opt_.profile_file))
		throw std::runtime_error("DDS profile '" + opt_.profile_file + "' not found");
	if (factory->load_XML_profiles_file(opt_.profile_file) != ReturnCode_t::RETCODE_OK)
		throw std::runtime_error("DDS profile '" + opt_.profile_file +
		                         "' does not parse as Fast DDS XML profiles");
	participant_ = factory->create_participant_with_profile(
	    static_cast<fdds::DomainId_t>(opt_.domain_id), opt_.participant_profile, listener,
	    listener ? fdds::StatusMask::all() : fdds::StatusMask::none());
	if (!participant_)
		throw std::runtime_error("DDS profile '" + opt_.profile_file +
		                         "': cannot create a participant from its profile '" +
		                         opt_.participant_profile + "'");
	publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
	subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
	if (!publisher_ || !subscriber_)
		throw std::runtime_error("DDS: cannot create publisher/subscriber");
}

Participant::~Participant()
{
	if (!participant_) return;
	participant_->delete_contained_entities();
	fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport& type)
{
	if (auto it = topics_.find(name); it != topics_.end()) return it->second;
	if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
	    !participant_->find_type(type.get_type_name()))
		throw std::runtime_error("DDS: cannot register type " + type.get_type_name());
	fdds::Topic* t =
	    participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
	if (!t) throw std::runtime_error("DDS: cannot create topic " + name);
	topics_[name] = t;
	return t;
}

namespace
{
template <class Qos>
void applyKind(Qos& q, TopicKind k, const DdsOptions& o)
{
	q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
	q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
	switch (k)
	{
		case TopicKind::Stream:
			q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
			q.history().depth = 100;
			break;
		case TopicKind::Sensor:
			q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
			q.history().depth = o.sensor_queue_depth;
			q.resource_limits().max_samples = std::max(5000, o.sensor_queue_depth);
			break;
		case TopicKind::Latched:
			q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
			q.history().depth = 1;
			break;
		case TopicKind::Alert:
			q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
			q.history().depth = 1;
			// One current alert per robot, for a whole fleet (the default of 10 instances
			// would silently reject the 11th robot).
			q.resource_limits().max_instances = o.fleet_size;
			q.resource_limits().max_samples_per_instance = 1;
			q.resource_limits().max_samples = o.fleet_size;
			break;
	}
	q.data_sharing().off();  // the profile's transport, really
}
}  // namespace

fdds::DataWriter* Participant::writer(fdds::Topic* t, TopicKind k, fdds::DataWriterListener* l)
{
	fdds::DataWriterQos q = publisher_->get_default_datawriter_qos();
	applyKind(q, k, opt_);
	// A lost packet is repaired after the next heartbeat: 50 ms, not Fast DDS's default 3 s.
	q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50000000);
	fdds::DataWriter* w = publisher_->create_datawriter(t, q, l);
	if (!w) throw std::runtime_error("DDS: cannot create a writer on " + t->get_name());
	return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* t, TopicKind k, fdds::DataReaderListener* l)
{
	fdds::DataReaderQos q = subscriber_->get_default_datareader_qos();
	applyKind(q, k, opt_);
	fdds::DataReader* r = subscriber_->create_datareader(t, q, l);
	if (!r) throw std::runtime_error("DDS: cannot create a reader on " + t->get_name());
	return r;
}

}  // namespace skidloc::dds
