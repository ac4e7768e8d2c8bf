#include <skidloc/io/errors.h>
#include <skidloc/recordings/bag_messages.h>
#include <skidloc/recordings/units.h>

#include <mrpt/maps/CSimplePointsMap.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

namespace skidloc::recordings
{
namespace
{
std::string lower(std::string s)
{
	for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	return s;
}

std::string listTopics(const std::vector<TopicInfo>& topics)
{
	std::string s;
	for (const auto& t : topics)
		s += (s.empty() ? "" : ", ") + t.name + " (" + plainType(t.type) + ", " +
		     std::to_string(t.messages) + ")";
	return s.empty() ? "none" : s;
}

std::string listNames(const std::vector<std::string>& v)
{
	std::string s;
	for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
	return s.empty() ? "none" : s;
}

bool ofType(const TopicInfo& t, const std::vector<std::string>& types)
{
	return std::find(types.begin(), types.end(), plainType(t.type)) != types.end();
}

template <class V>
double valueOf(const V& v, std::size_t i)
{
	return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

std::string plainType(const std::string& type)
{
	const auto p = type.find("/msg/");
	return p == std::string::npos ? type : type.substr(0, p) + "/" + type.substr(p + 5);
}

std::string chooseTopic(const std::vector<TopicInfo>& topics, const std::string& wanted,
                        const std::string& preferred, const std::vector<std::string>& types,
                        const std::string& what, const std::string& bag, bool required)
{
	std::string type_list;
	for (const auto& t : types) type_list += (type_list.empty() ? "" : " or ") + t;
	if (!wanted.empty())
	{
		for (const auto& t : topics)
			if (t.name == wanted)
			{
				if (!ofType(t, types))
					throw io::InputError(bag + ": topic '" + wanted + "' (" + what + ") is " +
					                     plainType(t.type) + ", not " + type_list);
				return wanted;
			}
		throw io::InputError(bag + ": no topic '" + wanted + "' (" + what +
		                     "); the bag has: " + listTopics(topics));
	}
	std::vector<std::string> candidates;
	for (const auto& t : topics)
		if (ofType(t, types))
		{
			if (t.name == preferred) return preferred;
			candidates.push_back(t.name);
		}
	if (candidates.size() == 1) return candidates.front();
	if (!required && candidates.empty()) return "";
	throw io::InputError(
	    bag + ": " +
	    (candidates.empty() ? "no " + type_list + " topic" : "several " + type_list + " topics") +
	    " for the " + what +
	    " (name one with its --*-topic flag); the bag has: " + listTopics(topics));
}

JointSelector::JointSelector(const ImportOptions& o, std::string topic)
    : o_(o), topic_(std::move(topic))
{
}

void JointSelector::resolve(const std::vector<std::string>& names)
{
	names_ = names;
	left_.clear(), right_.clear();
	const auto find =
	    [&](const std::vector<std::string>& wanted, const char* side, std::vector<std::size_t>& out)
	{
		for (std::size_t i = 0; i < names.size(); ++i)
		{
			const bool match =
			    wanted.empty() ? lower(names[i]).find(side) != std::string::npos
			                   : std::find(wanted.begin(), wanted.end(), names[i]) != wanted.end();
			if (match) out.push_back(i);
		}
		if (out.empty() || (!wanted.empty() && out.size() != wanted.size()))
			throw io::InputError(topic_ + ": a JointState without the " + side + " wheel joints " +
			                     (wanted.empty() ? "(none named *" + std::string(side) + "*)"
			                                     : "'" + listNames(wanted) + "'") +
			                     "; its joints: " + listNames(names) + " (--" + side +
			                     "-joints NAME,...)");
	};
	find(o_.left_joints, "left", left_);
	find(o_.right_joints, "right", right_);
}

std::optional<WheelRecord> JointSelector::wheels(const JointSample& m, StreamStats& st)
{
	++st.read;
	if (*m.names != names_) resolve(*m.names);
	const auto& v = o_.joint_positions ? *m.position : *m.velocity;
	if (v.size() != m.names->size())
		throw io::InputError(topic_ + ": JointState message " + std::to_string(st.read) + " has " +
		                     std::to_string(v.size()) + " " +
		                     (o_.joint_positions ? "positions" : "velocities") + " for " +
		                     std::to_string(m.names->size()) + " joints" +
		                     (o_.joint_positions ? "" : " (positions only? --joint-positions)"));
	const auto mean = [&](const std::vector<std::size_t>& idx, bool left)
	{
		double s = 0;
		for (auto i : idx) s += valueOf(v, i);
		return wheelValue(s / double(idx.size()), left, o_);
	};
	WheelRecord w{m.t, mean(left_, true), mean(right_, false)};
	if (!std::isfinite(w.left) || !std::isfinite(w.right) || !std::isfinite(w.t))
		return ++st.dropped["non_finite"], std::nullopt;
	return w;
}

mrpt::obs::CObservationPointCloud::Ptr cloudObservation(const CloudSample& m)
{
	int off[3] = {-1, -1, -1};
	for (const auto& f : m.fields)
		if (f.name.size() == 1 && f.name[0] >= 'x' && f.name[0] <= 'z' && f.datatype == 7)
			off[f.name[0] - 'x'] = static_cast<int>(f.offset);
	if (off[0] < 0 || off[1] < 0 || off[2] < 0 || m.big_endian || m.point_step < 12 ||
	    m.data->size() < m.points * m.point_step ||
	    std::size_t(*std::max_element(off, off + 3)) + 4 > m.point_step)
		return nullptr;
	auto pts = mrpt::maps::CSimplePointsMap::Create();
	pts->reserve(m.points);
	for (std::size_t i = 0; i < m.points; ++i)
	{
		float p[3];
		for (int k = 0; k < 3; ++k)
			std::memcpy(&p[k], m.data->data() + i * m.point_step + off[k], 4);
		if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
			pts->insertPoint(p[0], p[1], p[2]);
	}
	auto obs = mrpt::obs::CObservationPointCloud::Create();
	obs->timestamp = mrpt::Clock::fromDouble(m.t);
	obs->sensorLabel = m.frame;
	obs->pointcloud = pts;
	return obs;
}

void mountClouds(Recording& r, const Mounts& mounts, const ImportOptions& o,
                 const std::string& topic)
{
	for (auto& c : r.clouds)
	{
		if (const auto f = mounts.find(c->sensorLabel); f != mounts.end())
			c->sensorPose = f->second;
		else if (o.cloud_pose.size() == 6)
			c->sensorPose = mrpt::poses::CPose3D(o.cloud_pose[0], o.cloud_pose[1], o.cloud_pose[2],
			                                     o.cloud_pose[5], o.cloud_pose[4], o.cloud_pose[3]);
		else
			throw io::InputError(topic + ": point clouds in frame '" + c->sensorLabel +
			                     "', which /tf_static does not mount: give the sensor's pose "
			                     "with --cloud-pose x,y,z,roll,pitch,yaw");
	}
}

namespace
{
template <class V, class Time>
void order(V& v, StreamStats& st, Time&& time)
{
	for (std::size_t i = 1; i < v.size(); ++i) st.reordered += time(v[i]) < time(v[i - 1]);
	std::stable_sort(v.begin(), v.end(),
	                 [&](const auto& a, const auto& b) { return time(a) < time(b); });
	V out;
	out.reserve(v.size());
	for (auto& x : v)
		if (out.empty() || time(x) > time(out.back()))
			out.push_back(std::move(x));
		else
			++st.dropped["same_time"];
	v = std::move(out);
}
}  // namespace

void putInTimeOrder(Recording& r)
{
	const auto t = [](const auto& s) { return s.t; };
	order(r.imu, r.imu_stats, t);
	order(r.wheels, r.wheel_stats, t);
	order(r.reference, r.reference_stats, t);
	order(r.clouds, r.cloud_stats,
	      [](const auto& c) { return mrpt::Clock::toDouble(c->timestamp); });
}

}  // namespace skidloc::recordings
