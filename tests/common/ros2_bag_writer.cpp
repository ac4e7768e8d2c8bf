#include "bag_writers.h"

#include <geometry_msgs.h>
#include <nav_msgs.h>
#include <sensor_msgs.h>
#include <tf2_msgs.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace skidloc::test
{
namespace
{
namespace fs = std::filesystem;
using builtin_interfaces::msg::dds_::Time_;

Time_ stamp(double t)
{
	Time_ s;
	const double sec = std::floor(t);
	s.sec(static_cast<int32_t>(sec));
	s.nanosec(static_cast<uint32_t>(std::llround((t - sec) * 1e9)));
	return s;
}

/** The CDR bytes of `m` as rmw_fastrtps writes them into a bag (encapsulation header first). */
template <class Msg>
std::vector<char> cdr(const Msg& m)
{
	std::vector<char> buf(Msg::getCdrSerializedSize(m) + 64);
	eprosima::fastcdr::FastBuffer fb(buf.data(), buf.size());
	eprosima::fastcdr::Cdr c(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
	                         eprosima::fastcdr::Cdr::DDS_CDR);
	c.serialize_encapsulation();
	m.serialize(c);
	buf.resize(c.getSerializedDataLength());
	return buf;
}

class Db
{
public:
	explicit Db(const std::string& f)
	{
		if (sqlite3_open(f.c_str(), &db_) != SQLITE_OK)
			throw std::runtime_error("sqlite open " + f);
		exec(
		    "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
		    "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)");
		exec(
		    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp "
		    "INTEGER NOT NULL, data BLOB NOT NULL)");
		exec("BEGIN");
	}
	~Db()
	{
		exec("COMMIT");
		sqlite3_close(db_);
	}
	void exec(const std::string& sql)
	{
		if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
			throw std::runtime_error("sqlite: " + std::string(sqlite3_errmsg(db_)));
	}
	int topic(const std::string& name, const std::string& type)
	{
		if (auto it = ids_.find(name); it != ids_.end()) return it->second;
		const int id = int(ids_.size()) + 1;
		exec("INSERT INTO topics VALUES(" + std::to_string(id) + ", '" + name + "', '" + type +
		     "', 'cdr', '')");
		return ids_[name] = id;
	}
	template <class Msg>
	void message(const std::string& topic, const std::string& type, double t, const Msg& m)
	{
		const int id = this->topic(topic, type);
		const auto bytes = cdr(m);
		sqlite3_stmt* st = nullptr;
		sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?,?,?)", -1,
		                   &st, nullptr);
		sqlite3_bind_int(st, 1, id);
		sqlite3_bind_int64(st, 2, static_cast<sqlite3_int64>(std::llround(t * 1e9)));
		sqlite3_bind_blob(st, 3, bytes.data(), int(bytes.size()), SQLITE_TRANSIENT);
		if (sqlite3_step(st) != SQLITE_DONE) throw std::runtime_error("sqlite insert");
		sqlite3_finalize(st);
	}

private:
	sqlite3* db_ = nullptr;
	std::map<std::string, int> ids_;
};

geometry_msgs::msg::dds_::Pose_ pose(const Eigen::Vector3d& p, const Eigen::Vector4d& q)
{
	geometry_msgs::msg::dds_::Pose_ o;
	o.position().x(p.x()), o.position().y(p.y()), o.position().z(p.z());
	o.orientation().x(q[0]), o.orientation().y(q[1]), o.orientation().z(q[2]),
	    o.orientation().w(q[3]);
	return o;
}

void writeClouds(Db& db, const BagContents& c)
{
	for (const auto& k : c.clouds)
	{
		sensor_msgs::msg::dds_::PointCloud2_ m;
		m.header().stamp(stamp(k.t));
		m.header().frame_id(k.frame);
		m.height(1), m.width(uint32_t(k.points.size()));
		for (int i = 0; i < 3; ++i)
		{
			sensor_msgs::msg::dds_::PointField_ f;
			f.name(std::string(1, char('x' + i))), f.offset(uint32_t(4 * i)), f.datatype(7),
			    f.count(1);
			m.fields().push_back(f);
		}
		m.point_step(12), m.row_step(uint32_t(12 * k.points.size()));
		for (const auto& p : k.points)
		{
			const auto* b = reinterpret_cast<const uint8_t*>(p.data());
			m.data().insert(m.data().end(), b, b + 12);
		}
		db.message(c.cloud_topic, "sensor_msgs/msg/PointCloud2", k.t, m);
	}
	if (c.mounts.empty()) return;
	tf2_msgs::msg::dds_::TFMessage_ tf;
	for (const auto& mt : c.mounts)
	{
		geometry_msgs::msg::dds_::TransformStamped_ ts;
		ts.header().frame_id("base_link");
		ts.child_frame_id(mt.child);
		ts.transform().translation().x(mt.p.x()), ts.transform().translation().y(mt.p.y()),
		    ts.transform().translation().z(mt.p.z());
		ts.transform().rotation().x(mt.q[0]), ts.transform().rotation().y(mt.q[1]),
		    ts.transform().rotation().z(mt.q[2]), ts.transform().rotation().w(mt.q[3]);
		tf.transforms().push_back(ts);
	}
	db.message("/tf_static", "tf2_msgs/msg/TFMessage", c.imu.empty() ? 0 : c.imu.front().t, tf);
}
}  // namespace

std::string writeRos2Bag(const std::string& dir, const BagContents& c)
{
	fs::create_directories(dir);
	const std::string name = fs::path(dir).filename().string() + "_0.db3";
	{
		std::ofstream meta(fs::path(dir) / "metadata.yaml");
		meta << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
		     << "  relative_file_paths:\n    - " << name << "\n";
	}
	Db db((fs::path(dir) / name).string());
	for (const auto& s : c.imu)
	{
		sensor_msgs::msg::dds_::Imu_ m;
		m.header().stamp(stamp(s.t));
		m.angular_velocity().x(s.gyro.x()), m.angular_velocity().y(s.gyro.y()),
		    m.angular_velocity().z(s.gyro.z());
		m.linear_acceleration().x(s.accel.x()), m.linear_acceleration().y(s.accel.y()),
		    m.linear_acceleration().z(s.accel.z());
		db.message(c.imu_topic, "sensor_msgs/msg/Imu", s.t, m);
	}
	for (const auto& j : c.joints)
	{
		sensor_msgs::msg::dds_::JointState_ m;
		m.header().stamp(stamp(j.t));
		m.name(j.names), m.position(j.position), m.velocity(j.velocity);
		db.message(c.joints_topic, "sensor_msgs/msg/JointState", j.t, m);
	}
	for (const auto& p : c.reference)
	{
		if (c.reference_type == "nav_msgs/Odometry")
		{
			nav_msgs::msg::dds_::Odometry_ m;
			m.header().stamp(stamp(p.t));
			m.pose().pose(pose(p.p, p.q));
			db.message(c.reference_topic, "nav_msgs/msg/Odometry", p.t, m);
		}
		else
		{
			geometry_msgs::msg::dds_::PoseStamped_ m;
			m.header().stamp(stamp(p.t));
			m.pose(pose(p.p, p.q));
			db.message(c.reference_topic, "geometry_msgs/msg/PoseStamped", p.t, m);
		}
	}
	writeClouds(db, c);
	return (fs::path(dir) / name).string();
}

}  // namespace skidloc::test
