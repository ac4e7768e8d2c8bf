#include "bag_writers.h"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>

namespace skidloc::test
{
namespace
{
geometry_msgs::Pose pose(const Eigen::Vector3d& p, const Eigen::Vector4d& q)
{
	geometry_msgs::Pose o;
	o.position.x = p.x(), o.position.y = p.y(), o.position.z = p.z();
	o.orientation.x = q[0], o.orientation.y = q[1], o.orientation.z = q[2], o.orientation.w = q[3];
	return o;
}
}  // namespace

void writeRos1Bag(const std::string& file, const BagContents& c)
{
	rosbag::Bag bag(file, rosbag::bagmode::Write);
	bag.setCompression(rosbag::compression::LZ4);
	for (const auto& s : c.imu)
	{
		sensor_msgs::Imu m;
		m.header.stamp = ros::Time(s.t);
		m.angular_velocity.x = s.gyro.x(), m.angular_velocity.y = s.gyro.y(),
		m.angular_velocity.z = s.gyro.z();
		m.linear_acceleration.x = s.accel.x(), m.linear_acceleration.y = s.accel.y(),
		m.linear_acceleration.z = s.accel.z();
		bag.write(c.imu_topic, m.header.stamp, m);
	}
	for (const auto& j : c.joints)
	{
		sensor_msgs::JointState m;
		m.header.stamp = ros::Time(j.t);
		m.name = j.names, m.position = j.position, m.velocity = j.velocity;
		bag.write(c.joints_topic, m.header.stamp, m);
	}
	for (const auto& p : c.reference)
	{
		if (c.reference_type == "nav_msgs/Odometry")
		{
			nav_msgs::Odometry m;
			m.header.stamp = ros::Time(p.t);
			m.pose.pose = pose(p.p, p.q);
			bag.write(c.reference_topic, m.header.stamp, m);
		}
		else
		{
			geometry_msgs::PoseStamped m;
			m.header.stamp = ros::Time(p.t);
			m.pose = pose(p.p, p.q);
			bag.write(c.reference_topic, m.header.stamp, m);
		}
	}
	for (const auto& k : c.clouds)
	{
		sensor_msgs::PointCloud2 m;
		m.header.stamp = ros::Time(k.t);
		m.header.frame_id = k.frame;
		m.height = 1, m.width = uint32_t(k.points.size());
		for (int i = 0; i < 3; ++i)
		{
			sensor_msgs::PointField f;
			f.name = std::string(1, char('x' + i)), f.offset = uint32_t(4 * i), f.datatype = 7,
			f.count = 1;
			m.fields.push_back(f);
		}
		m.point_step = 12, m.row_step = uint32_t(12 * k.points.size());
		m.data.resize(12 * k.points.size());
		for (std::size_t i = 0; i < k.points.size(); ++i)
			std::memcpy(m.data.data() + 12 * i, k.points[i].data(), 12);
		bag.write(c.cloud_topic, m.header.stamp, m);
	}
	if (!c.mounts.empty())
	{
		tf2_msgs::TFMessage tf;
		for (const auto& mt : c.mounts)
		{
			geometry_msgs::TransformStamped ts;
			ts.header.frame_id = "base_link";
			ts.child_frame_id = mt.child;
			ts.transform.translation.x = mt.p.x(), ts.transform.translation.y = mt.p.y(),
			ts.transform.translation.z = mt.p.z();
			ts.transform.rotation.x = mt.q[0], ts.transform.rotation.y = mt.q[1],
			ts.transform.rotation.z = mt.q[2], ts.transform.rotation.w = mt.q[3];
			tf.transforms.push_back(ts);
		}
		bag.write("/tf_static", ros::Time(c.imu.empty() ? 1.0 : c.imu.front().t), tf);
	}
}

}  // namespace skidloc::test
