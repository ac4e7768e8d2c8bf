#include "participant.h"
#include "time_conv.h"

#include <skidloc/dds/sensor_io.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <sensor_msgsPubSubTypes.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

namespace skidloc::dds
{
long long monotonicNs()
{
	return std::chrono::duration_cast<std::chrono::nanoseconds>(
	           std::chrono::steady_clock::now().time_since_epoch())
	    .count();
}

class SensorPublisher::Impl
{
public:
	Impl(const DdsOptions& o, long ticks) : o_(o), p_(o), rad_per_tick_(2 * M_PI / double(ticks))
	{
		imu_ = p_.writer(p_.topic<sensor_msgs::msg::dds_::Imu_PubSubType>(o.topic_imu),
		                 TopicKind::Sensor);
		joints_ = p_.writer(p_.topic<sensor_msgs::msg::dds_::JointState_PubSubType>(o.topic_joints),
		                    TopicKind::Sensor);
		imu_msg_.header().frame_id(o.imu_frame);
		imu_msg_.orientation_covariance()[0] = -1;  // no orientation (REP 145)
		joint_msg_.name({o.left_joint, o.right_joint});
	}

	bool publish(const mrpt::obs::CObservation& obs, long long* sent)
	{
		using namespace mrpt::obs;
		if (const auto* imu = dynamic_cast<const CObservationIMU*>(&obs))
		{
			toTime(imu->timestamp, imu_msg_.header().stamp());
			auto& w = imu_msg_.angular_velocity();
			w.x(imu->get(IMU_WX)), w.y(imu->get(IMU_WY)), w.z(imu->get(IMU_WZ));
			auto& a = imu_msg_.linear_acceleration();
			a.x(imu->get(IMU_X_ACC)), a.y(imu->get(IMU_Y_ACC)), a.z(imu->get(IMU_Z_ACC));
			if (sent) *sent = monotonicNs();
			imu_->write(&imu_msg_);
			return ++published_, true;
		}
		if (const auto* odo = dynamic_cast<const CObservationOdometry*>(&obs))
		{
			if (!odo->hasEncodersInfo) return false;  // JointState carries wheel angles
			toTime(odo->timestamp, joint_msg_.header().stamp());
			const double l = odo->encoderLeftTicks * rad_per_tick_;
			const double r = odo->encoderRightTicks * rad_per_tick_;
			joint_msg_.position({l, r});
			const double t = mrpt::Clock::toDouble(odo->timestamp);
			if (last_ && t > last_->t)
				joint_msg_.velocity(
				    {(l - last_->l) / (t - last_->t), (r - last_->r) / (t - last_->t)});
			else
				joint_msg_.velocity({});
			last_ = Last{t, l, r};
			if (sent) *sent = monotonicNs();
			joints_->write(&joint_msg_);
			return ++published_, true;
		}
		return false;
	}

	bool publish(const mrpt::obs::CAction& act, long long* sent)
	{
		const auto* ss = dynamic_cast<const CActionSkidSteerMovement*>(&act);
		if (!ss) return false;
		toTime(ss->timestamp, joint_msg_.header().stamp());
		joint_msg_.position({});
		joint_msg_.velocity({ss->omega_left, ss->omega_right});
		if (sent) *sent = monotonicNs();
		joints_->write(&joint_msg_);
		return ++published_, true;
	}

	bool waitForSubscribers(double timeout, int n)
	{
		const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
		for (;;)
		{
			fdds::PublicationMatchedStatus a, b;
			imu_->get_publication_matched_status(a);
			joints_->get_publication_matched_status(b);
			if (a.current_count >= n && b.current_count >= n) return true;
			if (std::chrono::steady_clock::now() > end) return false;
			std::this_thread::sleep_for(std::chrono::milliseconds(20));
		}
	}

	bool flush(double timeout)
	{
		const eprosima::fastrtps::Duration_t d(timeout);
		return imu_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK &&
		       joints_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
	}

	std::size_t published_ = 0;

private:
	struct Last
	{
		double t, l, r;
	};
	DdsOptions o_;
	Participant p_;
	double rad_per_tick_;
	fdds::DataWriter *imu_, *joints_;
	sensor_msgs::msg::dds_::Imu_ imu_msg_;
	sensor_msgs::msg::dds_::JointState_ joint_msg_;
	std::optional<Last> last_;
};

SensorPublisher::SensorPublisher(const DdsOptions& o, long ticks)
    : impl_(std::make_unique<Impl>(o, ticks))
{
}
SensorPublisher::~SensorPublisher() = default;
bool SensorPublisher::publish(const mrpt::obs::CObservation& o, long long* s)
{
	return impl_->publish(o, s);
}
bool SensorPublisher::publish(const mrpt::obs::CAction& a, long long* s)
{
	return impl_->publish(a, s);
}
bool SensorPublisher::waitForSubscribers(double t, int n)
{
	return impl_->waitForSubscribers(t, n);
}
bool SensorPublisher::flush(double t)
{
	return impl_->flush(t);
}
std::size_t SensorPublisher::published() const
{
	return impl_->published_;
}

}  // namespace skidloc::dds
