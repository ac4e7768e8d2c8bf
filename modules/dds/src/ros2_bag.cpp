#include "sqlite_db.h"

#include <skidloc/dds/ros2_bag.h>
#include <skidloc/io/errors.h>
#include <skidloc/recordings/bag_messages.h>
#include <skidloc/recordings/units.h>

#include <geometry_msgs.h>
#include <nav_msgs.h>
#include <sensor_msgs.h>
#include <tf2_msgs.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <mrpt/containers/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

namespace skidloc::dds
{
namespace fs = std::filesystem;
using namespace skidloc::recordings;

namespace
{
bool startsAsSqlite(const fs::path& p)
{
	std::ifstream f(p, std::ios::binary);
	char head[16] = {};
	f.read(head, 16);
	return f && std::string(head, 16) == std::string("SQLite format 3\0", 16);
}

/** The .db3 files of a bag: metadata.yaml's list, or the folder's *.db3 in name order. */
std::vector<fs::path> bagFiles(const std::string& path)
{
	if (!fs::is_directory(path)) return {path};
	const fs::path dir(path), meta = dir / "metadata.yaml";
	std::vector<fs::path> files;
	if (fs::exists(meta))
	{
		std::string storage, compression;
		try
		{
			const auto y = mrpt::containers::yaml::FromFile(meta.string());
			const auto& info = y["rosbag2_bagfile_information"];
			storage = info.getOrDefault<std::string>("storage_identifier", "sqlite3");
			compression = info.getOrDefault<std::string>("compression_format", "");
			for (const auto& f : info["relative_file_paths"].asSequence())
				files.push_back(dir / f.as<std::string>());
		}
		catch (const std::exception& e)
		{
			throw io::InputError(meta.string() +
			                     ": not rosbag2 metadata (rosbag2_bagfile_information with "
			                     "relative_file_paths): " +
			                     io::oneLine(e));
		}
		if (!compression.empty())
			throw io::InputError(meta.string() + ": a bag compressed with '" + compression +
			                     "': decompress it first (`ros2 bag decompress`)");
		if (storage != "sqlite3")
			throw io::InputError(meta.string() + ": storage '" + storage +
			                     "': skidloc reads rosbag2's sqlite3 storage (convert with `ros2 "
			                     "bag convert`)");
	}
	else
		for (const auto& e : fs::directory_iterator(dir))
			if (e.path().extension() == ".db3") files.push_back(e.path());
	std::sort(files.begin(), files.end());
	if (files.empty())
		throw io::InputError(path + ": a folder without metadata.yaml or .db3 files");
	return files;
}

double seconds(const builtin_interfaces::msg::dds_::Time_& t)
{
	return double(t.sec()) + 1e-9 * double(t.nanosec());
}

io::StampedPose pose(double t, const geometry_msgs::msg::dds_::Pose_& p)
{
	io::StampedPose s;
	s.t = t;
	s.position = {p.position().x(), p.position().y(), p.position().z()};
	const auto& q = p.orientation();
	s.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
	return s;
}

/** One topic's messages as read from the bag. */
struct Role
{
	enum Kind
	{
		imu,
		joints,
		reference,
		cloud,
		tf_static
	} kind;
	std::string type;
};

class Ros2Reader
{
public:
	Ros2Reader(std::string path, const ImportOptions& o) : path_(std::move(path)), o_(o) {}

	Recording read()
	{
		files_ = bagFiles(path_);
		for (const auto& f : files_)
			if (!startsAsSqlite(f))
				throw io::InputError(f.string() +
				                     ": not a rosbag2 sqlite3 file (no SQLite header)");
		chooseTopics();
		joints_.emplace(o_, path_ + ":" + topic_of_[Role::joints]);
		for (const auto& f : files_) readMessages(f.string());
		putInTimeOrder(r_);
		for (auto& p : r_.reference) p = referencePose(p, o_);
		if (!r_.clouds.empty()) mountClouds(r_, mounts_, o_, topic_of_[Role::cloud]);
		return std::move(r_);
	}

private:
	std::string path_;
	const ImportOptions& o_;
	std::vector<fs::path> files_;
	std::map<std::string, Role> roles_;  ///< by topic name
	std::map<Role::Kind, std::string> topic_of_;
	std::optional<JointSelector> joints_;
	Recording r_;
	Mounts mounts_;

	std::vector<TopicInfo> topics()
	{
		std::vector<TopicInfo> all;
		for (const auto& f : files_)
		{
			SqliteDb db(f.string());
			SqliteStatement st(db,
			                   "SELECT t.name, t.type, t.serialization_format, COUNT(m.id) FROM "
			                   "topics t LEFT JOIN messages m ON m.topic_id = t.id GROUP BY t.id");
			while (st.step())
			{
				const std::string name = st.text(0);
				if (st.text(2) != "cdr")
					throw io::InputError(f.string() + ": topic '" + name + "' is serialised as '" +
					                     st.text(2) + "', not CDR");
				auto it = std::find_if(all.begin(), all.end(),
				                       [&](const TopicInfo& t) { return t.name == name; });
				if (it == all.end()) it = all.insert(all.end(), {name, st.text(1), 0});
				it->messages += std::size_t(st.integer(3));
			}
		}
		return all;
	}

	void chooseTopics()
	{
		const auto all = topics();
		const auto pick = [&](Role::Kind k, const std::string& wanted, const char* preferred,
		                      const std::vector<std::string>& types, const char* what, bool req)
		{
			const auto name = chooseTopic(all, wanted, preferred, types, what, path_, req);
			if (name.empty()) return;
			const auto t = std::find_if(all.begin(), all.end(),
			                            [&](const TopicInfo& i) { return i.name == name; });
			roles_[name] = {k, plainType(t->type)};
			topic_of_[k] = name;
		};
		pick(Role::imu, o_.imu_topic, "/imu/data", {"sensor_msgs/Imu"}, "IMU", true);
		pick(Role::joints, o_.joints_topic, "/joint_states", {"sensor_msgs/JointState"},
		     "wheel joints", true);
		if (!o_.reference_topic.empty())
			pick(Role::reference, o_.reference_topic, "",
			     {"nav_msgs/Odometry", "geometry_msgs/PoseStamped"}, "reference", true);
		if (!o_.cloud_topic.empty())
		{
			pick(Role::cloud, o_.cloud_topic, "", {"sensor_msgs/PointCloud2"}, "point clouds",
			     true);
			pick(Role::tf_static, "", "/tf_static", {"tf2_msgs/TFMessage"}, "mounts", false);
			if (topic_of_.count(Role::tf_static) && topic_of_[Role::tf_static] != "/tf_static")
				roles_.erase(topic_of_[Role::tf_static]), topic_of_.erase(Role::tf_static);
		}
		for (auto& [k, stats] :
		     std::map<Role::Kind, StreamStats*>{{Role::imu, &r_.imu_stats},
		                                        {Role::joints, &r_.wheel_stats},
		                                        {Role::reference, &r_.reference_stats},
		                                        {Role::cloud, &r_.cloud_stats}})
			stats->source = path_ + ":" + (topic_of_.count(k) ? topic_of_[k] : "");
		r_.wheel_quantity = quantityOf(o_.wheel_unit);
		r_.ticks_per_rev = o_.ticks_per_rev;
	}

	template <class Msg>
	Msg decode(const SqliteStatement& st, const std::string& topic, std::size_t index) const
	{
		Msg m;
		std::vector<char> bytes(st.blob(2), st.blob(2) + st.bytes(2));
		try
		{
			eprosima::fastcdr::FastBuffer buf(bytes.data(), bytes.size());
			eprosima::fastcdr::Cdr cdr(buf, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
			                           eprosima::fastcdr::Cdr::DDS_CDR);
			cdr.read_encapsulation();
			m.deserialize(cdr);
		}
		catch (const eprosima::fastcdr::exception::Exception& e)
		{
			throw io::InputError(path_ + ": topic '" + topic + "', message " +
			                     std::to_string(index) + ": not a CDR " + roles_.at(topic).type +
			                     " (" + e.what() + ")");
		}
		return m;
	}

	double stamp(const SqliteStatement& st, const std_msgs::msg::dds_::Header_& h) const
	{
		return o_.header_stamps ? seconds(h.stamp()) : 1e-9 * double(st.integer(1));
	}

	void readMessages(const std::string& file)
	{
		SqliteDb db(file);
		std::string names;
		for (const auto& [name, role] : roles_)
		{
			std::string quoted;
			for (char c : name) quoted += c == '\'' ? std::string("''") : std::string(1, c);
			names += (names.empty() ? "'" : ",'") + quoted + "'";
		}
		SqliteStatement st(db,
		                   "SELECT t.name, m.timestamp, m.data FROM messages m JOIN topics t ON "
		                   "m.topic_id = t.id WHERE t.name IN (" +
		                       names + ") ORDER BY m.timestamp, m.id");
		std::map<std::string, std::size_t> index;
		while (st.step())
		{
			const std::string topic = st.text(0);
			handle(st, topic, ++index[topic]);
		}
	}

	void handle(const SqliteStatement& st, const std::string& topic, std::size_t i)
	{
		switch (roles_.at(topic).kind)
		{
			case Role::imu:
			{
				const auto m = decode<sensor_msgs::msg::dds_::Imu_>(st, topic, i);
				++r_.imu_stats.read;
				const auto& w = m.angular_velocity();
				const auto& a = m.linear_acceleration();
				auto rec = imuRecord(stamp(st, m.header()), {w.x(), w.y(), w.z()},
				                     {a.x(), a.y(), a.z()}, o_);
				if (!rec.gyro.allFinite() || !rec.accel.allFinite())
					++r_.imu_stats.dropped["non_finite"];
				else
					r_.imu.push_back(rec);
				break;
			}
			case Role::joints:
			{
				const auto m = decode<sensor_msgs::msg::dds_::JointState_>(st, topic, i);
				if (auto w = joints_->wheels(
				        {stamp(st, m.header()), &m.name(), &m.position(), &m.velocity()},
				        r_.wheel_stats))
					r_.wheels.push_back(*w);
				break;
			}
			case Role::reference:
				handleReference(st, topic, i);
				break;
			case Role::cloud:
				handleCloud(st, topic, i);
				break;
			case Role::tf_static:
				handleMounts(decode<tf2_msgs::msg::dds_::TFMessage_>(st, topic, i));
				break;
		}
	}

	void handleReference(const SqliteStatement& st, const std::string& topic, std::size_t i)
	{
		++r_.reference_stats.read;
		if (roles_.at(topic).type == "nav_msgs/Odometry")
		{
			const auto m = decode<nav_msgs::msg::dds_::Odometry_>(st, topic, i);
			r_.reference.push_back(pose(stamp(st, m.header()), m.pose().pose()));
		}
		else
		{
			const auto m = decode<geometry_msgs::msg::dds_::PoseStamped_>(st, topic, i);
			r_.reference.push_back(pose(stamp(st, m.header()), m.pose()));
		}
	}

	void handleCloud(const SqliteStatement& st, const std::string& topic, std::size_t i)
	{
		const auto m = decode<sensor_msgs::msg::dds_::PointCloud2_>(st, topic, i);
		++r_.cloud_stats.read;
		CloudSample s;
		s.t = stamp(st, m.header());
		s.frame = m.header().frame_id();
		for (const auto& f : m.fields()) s.fields.push_back({f.name(), f.offset(), f.datatype()});
		s.point_step = m.point_step();
		s.points = std::size_t(m.width()) * m.height();
		s.big_endian = m.is_bigendian();
		s.data = &m.data();
		if (auto obs = cloudObservation(s))
			r_.clouds.push_back(obs);
		else
			++r_.cloud_stats.dropped["unsupported_layout"];
	}

	void handleMounts(const tf2_msgs::msg::dds_::TFMessage_& m)
	{
		for (const auto& t : m.transforms())
		{
			const auto& p = t.transform().translation();
			const auto& q = t.transform().rotation();
			mounts_[t.child_frame_id()] = mrpt::poses::CPose3D(
			    mrpt::math::CQuaternionDouble(q.w(), q.x(), q.y(), q.z()), p.x(), p.y(), p.z());
		}
	}
};
}  // namespace

bool isRos2Bag(const std::string& path)
{
	std::error_code ec;
	if (fs::is_directory(path, ec))
	{
		if (fs::exists(fs::path(path) / "metadata.yaml")) return true;
		for (const auto& e : fs::directory_iterator(path, ec))
			if (e.path().extension() == ".db3") return true;
		return false;
	}
	return startsAsSqlite(path) || fs::path(path).extension() == ".db3";
}

Recording readRos2Bag(const std::string& path, const ImportOptions& o)
{
	o.validate();
	return Ros2Reader(path, o).read();
}

}  // namespace skidloc::dds
