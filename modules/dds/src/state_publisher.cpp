#include "participant.h"

#include <skidloc/dds/state_publisher.h>

#include <geometry_msgsPubSubTypes.h>
#include <nav_msgsPubSubTypes.h>
#include <skidloc_msgsPubSubTypes.h>

#include <Eigen/Geometry>
#include <cmath>

namespace skidloc::dds
{
namespace
{
template <class Q>
void setQuaternion(Q& q, const Eigen::Vector3d& euler)
{
	const Eigen::Quaterniond r = Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ()) *
	                             Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY()) *
	                             Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX());
	q.x(r.x()), q.y(r.y()), q.z(r.z()), q.w(r.w());
}
}  // namespace

class StatePublisher::Impl
{
public:
	explicit Impl(const DdsOptions& o) : p_(o)
	{
		odom_ = p_.writer(p_.topic<nav_msgs::msg::dds_::Odometry_PubSubType>(o.topic_odom),
		                  TopicKind::Stream);
		pose_ = p_.writer(p_.topic<geometry_msgs::msg::dds_::PoseStamped_PubSubType>(o.topic_pose),
		                  TopicKind::Stream);
		alert_ = p_.writer(p_.topic<skidloc_msgs::msg::dds_::SlideAlert_PubSubType>(o.topic_alert),
		                   TopicKind::Alert);
		calibration_ = p_.writer(
		    p_.topic<skidloc_msgs::msg::dds_::Calibration_PubSubType>(o.topic_calibration),
		    TopicKind::Alert);
		calibration_msg_.robot_id(o.robot_id);
		calibration_msg_.header().frame_id(o.base_frame);
		odom_msg_.header().frame_id(o.odom_frame);
		odom_msg_.child_frame_id(o.base_frame);
		pose_msg_.header().frame_id(o.odom_frame);
	}

	void publish(const estimation::EstimatorState& st)
	{
		// Odometry: pose in the odom frame with the filter's 6x6 covariance (x, y, z, roll,
		// pitch, yaw: ROS's order), twist in the body frame (REP 103/105: child frame).
		toTime(st.t, odom_msg_.header().stamp());
		auto& pose = odom_msg_.pose().pose();
		pose.position().x(st.position.x());
		pose.position().y(st.position.y());
		pose.position().z(st.position.z());
		setQuaternion(pose.orientation(), st.euler);
		auto& cov = odom_msg_.pose().covariance();
		for (int i = 0; i < 6; ++i)
			for (int j = 0; j < 6; ++j) cov[6 * i + j] = st.pose_cov(i, j);
		auto& tw = odom_msg_.twist().twist();
		tw.linear().x(st.velocity_body.x());
		tw.linear().y(st.velocity_body.y());
		tw.linear().z(st.velocity_body.z());
		tw.angular().z(st.yaw_rate);
		odom_->write(&odom_msg_);

		pose_msg_.header().stamp() = odom_msg_.header().stamp();
		pose_msg_.pose() = pose;
		pose_->write(&pose_msg_);
		++published_;
		publishCalibration(st);
	}

	/** The online calibration, once a second of data (keyed, transient-local). */
	void publishCalibration(const estimation::EstimatorState& st)
	{
		const auto& c = st.calibration;
		if (!std::isfinite(c.s0) || st.t < last_calibration_t_ + 1.0) return;
		last_calibration_t_ = st.t;
		toTime(st.t, calibration_msg_.header().stamp());
		calibration_msg_.s0(c.s0);
		calibration_msg_.s1(c.s1);
		calibration_msg_.wheel_scale(c.wheel_scale);
		calibration_msg_.s0_std(c.s0_std);
		calibration_msg_.s1_std(c.s1_std);
		calibration_msg_.wheel_scale_std(c.wheel_scale_std);
		calibration_msg_.effective_track_width(c.effective_track_width);
		calibration_msg_.effective_track_width_std(c.effective_track_width_std);
		calibration_->write(&calibration_msg_);
	}

	void publishAlert(const monitor::SlideEvent& e, bool started)
	{
		skidloc_msgs::msg::dds_::SlideAlert_ a;
		a.robot_id(p_.options().robot_id);
		a.header().frame_id(p_.options().odom_frame);
		toTime(started ? e.start : e.end, a.header().stamp());
		a.active(started);
		a.cause(monitor::toString(e.cause));
		a.severity(monitor::toString(e.severity));
		a.kind(monitor::toString(monitor::kindOf(e.cause)));
		toTime(e.start, a.start());
		if (!started) toTime(e.end, a.end());
		a.peak_s(e.peak_S);
		a.peak_residual(e.peak_residual);
		a.max_slip(e.max_slip);
		a.position().x(e.x);
		a.position().y(e.y);
		alert_->write(&a);
	}

	bool flush(double timeout)
	{
		const eprosima::fastrtps::Duration_t d(timeout);
		bool ok = true;
		for (auto* w : {odom_, pose_, alert_, calibration_})
			ok = w->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK && ok;
		return ok;
	}

	std::size_t published_ = 0;

private:
	Participant p_;
	fdds::DataWriter *odom_, *pose_, *alert_, *calibration_;
	nav_msgs::msg::dds_::Odometry_ odom_msg_;
	skidloc_msgs::msg::dds_::Calibration_ calibration_msg_;
	double last_calibration_t_ = -1e18;
	geometry_msgs::msg::dds_::PoseStamped_ pose_msg_;
};

StatePublisher::StatePublisher(const DdsOptions& o) : impl_(std::make_unique<Impl>(o)) {}
StatePublisher::~StatePublisher() = default;
void StatePublisher::publish(const estimation::EstimatorState& st)
{
	impl_->publish(st);
}
void StatePublisher::publishAlert(const monitor::SlideEvent& e, bool started)
{
	impl_->publishAlert(e, started);
}
std::size_t StatePublisher::published() const
{
	return impl_->published_;
}
bool StatePublisher::flush(double timeout)
{
	return impl_->flush(timeout);
}

}  // namespace skidloc::dds
