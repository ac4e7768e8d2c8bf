#include "participant.h"
#include "time_conv.h"

#include <skidloc/dds/sensor_io.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <sensor_msgsPubSubTypes.h>
#include <tf2_msgsPubSubTypes.h>

#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/poses/CPose3D.h>

#include <Eigen/Geometry>
#include <cstring>
#include <map>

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
		points_ =
		    p_.writer(p_.topic<sensor_msgs::msg::dds_::PointCloud2_PubSubType>(o.topic_points),
		              TopicKind::Sensor);
		tf_ = p_.writer(p_.topic<tf2_msgs::msg::dds_::TFMessage_PubSubType>(o.topic_tf_static),
		                TopicKind::Latched);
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
		if (const auto* pc = dynamic_cast<const CObservationPointCloud*>(&obs))
			return publishCloud(*pc, sent);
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

	/** A cloud in its sensor frame (frame_id = the sensor label); the first cloud of a label
	 *  also publishes its mounting pose on tf_static (base frame → sensor). */
	bool publishCloud(const mrpt::obs::CObservationPointCloud& pc, long long* sent)
	{
		if (!pc.pointcloud) return false;
		const std::string frame = pc.sensorLabel.empty() ? "lidar" : pc.sensorLabel;
		if (!mounts_.count(frame))
		{
			mounts_[frame] = pc.sensorPose;
			publishMounts(pc.timestamp);
		}
		auto& m = cloud_msg_;
		toTime(pc.timestamp, m.header().stamp());
		m.header().frame_id(frame);
		const auto& xs = pc.pointcloud->getPointsBufferRef_x();
		const auto& ys = pc.pointcloud->getPointsBufferRef_y();
		const auto& zs = pc.pointcloud->getPointsBufferRef_z();
		const uint32_t n = static_cast<uint32_t>(xs.size());
		m.height(1), m.width(n), m.is_bigendian(false), m.point_step(12), m.row_step(12 * n);
		m.is_dense(true);
		if (m.fields().empty())
			for (uint32_t k = 0; k < 3; ++k)
			{
				sensor_msgs::msg::dds_::PointField_ f;
				f.name(std::string(1, char('x' + k)));
				f.offset(4 * k), f.datatype(7), f.count(1);  // FLOAT32
				m.fields().push_back(f);
			}
		auto& d = m.data();
		d.resize(std::size_t(12) * n);
		for (uint32_t i = 0; i < n; ++i)
		{
			const float v[3] = {xs[i], ys[i], zs[i]};
			std::memcpy(d.data() + 12 * std::size_t(i), v, 12);  // little-endian hosts
		}
		if (sent) *sent = monotonicNs();
		points_->write(&m);
		return ++published_, true;
	}

	void publishMounts(const mrpt::Clock::time_point& stamp)
	{
		tf2_msgs::msg::dds_::TFMessage_ msg;
		for (const auto& [frame, pose] : mounts_)
		{
			geometry_msgs::msg::dds_::TransformStamped_ t;
			toTime(stamp, t.header().stamp());
			t.header().frame_id(o_.base_frame);
			t.child_frame_id(frame);
			t.transform().translation().x(pose.x());
			t.transform().translation().y(pose.y());
			t.transform().translation().z(pose.z());
			mrpt::math::CQuaternionDouble q;  // (r = w, x, y, z)
			pose.getAsQuaternion(q);
			t.transform().rotation().w(q.r()), t.transform().rotation().x(q.x());
			t.transform().rotation().y(q.y()), t.transform().rotation().z(q.z());
			msg.transforms().push_back(t);
		}
		tf_->write(&msg);
	}

	bool waitForSubscribers(double timeout, int n)
	{
		const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
		for (;;)
		{
			fdds::PublicationMatchedStatus a, b;
			imu_->get_publication_matched_status(a);
			joints_->get_publication_matched_status(b);
			if (a.current_count >= n && b.current_count >= n)
			{
				std::this_thread::sleep_for(std::chrono::milliseconds(500));
				return true;
			}
			if (std::chrono::steady_clock::now() > end) return false;
			std::this_thread::sleep_for(std::chrono::milliseconds(20));
		}
	}

	bool flush(double timeout)
	{
		const eprosima::fastrtps::Duration_t d(timeout);
		bool ok = true;
		for (auto* w : {imu_, joints_, points_, tf_})
			ok = w->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK && ok;
		return ok;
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
	fdds::DataWriter *imu_, *joints_, *points_, *tf_;
	sensor_msgs::msg::dds_::PointCloud2_ cloud_msg_;
	std::map<std::string, mrpt::poses::CPose3D> mounts_;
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
