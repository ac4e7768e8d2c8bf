#include <skidloc/io/errors.h>
#include <skidloc/recordings/bag_messages.h>
#include <skidloc/recordings/ros1_bag.h>
#include <skidloc/recordings/units.h>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <fstream>

namespace skidloc::recordings
{
namespace
{
double seconds(const ros::Time& t)
{
	return t.toSec();
}

io::StampedPose pose(double t, const geometry_msgs::Pose& p)
{
	io::StampedPose s;
	s.t = t;
	s.position = {p.position.x, p.position.y, p.position.z};
	s.orientation =
	    Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
	return s;
}

class Ros1Reader
{
public:
	Ros1Reader(const std::string& path, const ImportOptions& o) : path_(path), o_(o) {}

	Recording read()
	{
		rosbag::Bag bag(path_, rosbag::bagmode::Read);
		chooseTopics(bag);
		rosbag::View view(bag, rosbag::TopicQuery(selected_));
		JointSelector joints(o_, path_ + ":" + joints_topic_);
		for (const rosbag::MessageInstance& m : view) handle(m, joints);
		putInTimeOrder(r_);
		for (auto& p : r_.reference) p = referencePose(p, o_);
		if (!r_.clouds.empty()) mountClouds(r_, mounts_, o_, cloud_topic_);
		return std::move(r_);
	}

private:
	const std::string path_;
	const ImportOptions& o_;
	Recording r_;
	std::string imu_topic_, joints_topic_, reference_topic_, cloud_topic_;
	std::vector<std::string> selected_;
	Mounts mounts_;

	void chooseTopics(rosbag::Bag& bag)
	{
		std::vector<TopicInfo> topics;
		rosbag::View all(bag);
		for (const auto* c : all.getConnections())
		{
			auto it = std::find_if(topics.begin(), topics.end(),
			                       [&](const TopicInfo& t) { return t.name == c->topic; });
			if (it == topics.end()) topics.push_back({c->topic, c->datatype, 0});
		}
		for (auto& t : topics) t.messages = rosbag::View(bag, rosbag::TopicQuery(t.name)).size();
		imu_topic_ =
		    chooseTopic(topics, o_.imu_topic, "/imu/data", {"sensor_msgs/Imu"}, "IMU", path_, true);
		joints_topic_ = chooseTopic(topics, o_.joints_topic, "/joint_states",
		                            {"sensor_msgs/JointState"}, "wheel joints", path_, true);
		if (!o_.reference_topic.empty())
			reference_topic_ = chooseTopic(topics, o_.reference_topic, "",
			                               {"nav_msgs/Odometry", "geometry_msgs/PoseStamped"},
			                               "reference", path_, true);
		if (!o_.cloud_topic.empty())
			cloud_topic_ = chooseTopic(topics, o_.cloud_topic, "", {"sensor_msgs/PointCloud2"},
			                           "point clouds", path_, true);
		selected_ = {imu_topic_, joints_topic_};
		if (!reference_topic_.empty()) selected_.push_back(reference_topic_);
		if (!cloud_topic_.empty())
		{
			selected_.push_back(cloud_topic_);
			selected_.push_back("/tf_static");
		}
		r_.imu_stats.source = path_ + ":" + imu_topic_;
		r_.wheel_stats.source = path_ + ":" + joints_topic_;
		r_.reference_stats.source = path_ + ":" + reference_topic_;
		r_.cloud_stats.source = path_ + ":" + cloud_topic_;
		r_.wheel_quantity = quantityOf(o_.wheel_unit);
		r_.ticks_per_rev = o_.ticks_per_rev;
	}

	/** The message as T, or an error naming the bag, topic and type (a definition whose MD5
	 *  differs from the ROS 1 headers' is not read). */
	template <class T>
	boost::shared_ptr<T> instantiate(const rosbag::MessageInstance& m) const
	{
		auto p = m.instantiate<T>();
		if (!p)
			throw io::InputError(path_ + ": topic '" + m.getTopic() + "': a " + m.getDataType() +
			                     " whose definition (MD5 " + m.getMD5Sum() +
			                     ") is not this ROS's: not read");
		return p;
	}

	double stamp(const rosbag::MessageInstance& m, const std_msgs::Header& h) const
	{
		return o_.header_stamps ? seconds(h.stamp) : seconds(m.getTime());
	}

	void handle(const rosbag::MessageInstance& m, JointSelector& joints)
	{
		const std::string& topic = m.getTopic();
		if (topic == imu_topic_)
		{
			const auto s = instantiate<sensor_msgs::Imu>(m);
			++r_.imu_stats.read;
			const auto& w = s->angular_velocity;
			const auto& a = s->linear_acceleration;
			auto rec = imuRecord(stamp(m, s->header), {w.x, w.y, w.z}, {a.x, a.y, a.z}, o_);
			if (!rec.gyro.allFinite() || !rec.accel.allFinite())
				++r_.imu_stats.dropped["non_finite"];
			else
				r_.imu.push_back(rec);
		}
		else if (topic == joints_topic_)
		{
			const auto s = instantiate<sensor_msgs::JointState>(m);
			if (auto w = joints.wheels({stamp(m, s->header), &s->name, &s->position, &s->velocity},
			                           r_.wheel_stats))
				r_.wheels.push_back(*w);
		}
		else if (topic == reference_topic_)
			handleReference(m);
		else if (topic == cloud_topic_)
			handleCloud(m);
		else if (topic == "/tf_static")
			if (const auto tf = m.instantiate<tf2_msgs::TFMessage>())
				for (const auto& t : tf->transforms)
				{
					const auto& q = t.transform.rotation;
					const auto& p = t.transform.translation;
					mounts_[t.child_frame_id] = mrpt::poses::CPose3D(
					    mrpt::math::CQuaternionDouble(q.w, q.x, q.y, q.z), p.x, p.y, p.z);
				}
	}

	void handleReference(const rosbag::MessageInstance& m)
	{
		++r_.reference_stats.read;
		if (m.getDataType() == "nav_msgs/Odometry")
		{
			const auto o = instantiate<nav_msgs::Odometry>(m);
			r_.reference.push_back(pose(stamp(m, o->header), o->pose.pose));
		}
		else
		{
			const auto p = instantiate<geometry_msgs::PoseStamped>(m);
			r_.reference.push_back(pose(stamp(m, p->header), p->pose));
		}
	}

	void handleCloud(const rosbag::MessageInstance& m)
	{
		const auto c = instantiate<sensor_msgs::PointCloud2>(m);
		++r_.cloud_stats.read;
		CloudSample s;
		s.t = stamp(m, c->header);
		s.frame = c->header.frame_id;
		for (const auto& f : c->fields) s.fields.push_back({f.name, f.offset, f.datatype});
		s.point_step = c->point_step;
		s.points = std::size_t(c->width) * c->height;
		s.big_endian = c->is_bigendian;
		s.data = &c->data;
		if (auto obs = cloudObservation(s))
			r_.clouds.push_back(obs);
		else
			++r_.cloud_stats.dropped["unsupported_layout"];
	}
};
}  // namespace

bool isRos1Bag(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	char head[13] = {};
	f.read(head, 12);
	return f && std::string(head, 12) == "#ROSBAG V2.0";
}

Recording readRos1Bag(const std::string& path, const ImportOptions& o)
{
	o.validate();
	if (!isRos1Bag(path))
		throw io::InputError(path + ": not a ROS 1 bag (no '#ROSBAG V2.0' header)");
	try
	{
		return Ros1Reader(path, o).read();
	}
	catch (const rosbag::BagException& e)
	{
		throw io::InputError(path + ": " + e.what());
	}
	catch (const ros::Exception& e)  // a message cut short (ros::serialization)
	{
		throw io::InputError(path + ": " + e.what());
	}
}

}  // namespace skidloc::recordings
