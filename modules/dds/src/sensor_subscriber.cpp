#include "participant.h"
#include "time_conv.h"

#include <skidloc/dds/sensor_io.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <sensor_msgsPubSubTypes.h>
#include <tf2_msgsPubSubTypes.h>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/poses/CPose3D.h>

#include <cstring>
#include <deque>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

namespace skidloc::dds
{
class SensorSubscriber::Impl
{
public:
	Impl(const DdsOptions& o, long ticks, Sink sink, Report report)
	    : o_(o),
	      ticks_per_rad_(double(ticks) / (2 * M_PI)),
	      sink_(std::move(sink)),
	      report_(std::move(report)),
	      p_(o)
	{
		imu_ = p_.reader(p_.topic<sensor_msgs::msg::dds_::Imu_PubSubType>(o.topic_imu),
		                 TopicKind::Sensor, &imu_listener_);
		joints_ = p_.reader(p_.topic<sensor_msgs::msg::dds_::JointState_PubSubType>(o.topic_joints),
		                    TopicKind::Sensor, &joint_listener_);
		points_ =
		    p_.reader(p_.topic<sensor_msgs::msg::dds_::PointCloud2_PubSubType>(o.topic_points),
		              TopicKind::Sensor, &points_listener_);
		tf_ = p_.reader(p_.topic<tf2_msgs::msg::dds_::TFMessage_PubSubType>(o.topic_tf_static),
		                TopicKind::Latched, &tf_listener_);
	}

	~Impl()
	{
		// Readers first (their listeners point into this object), then the participant.
		for (auto* r : {imu_, joints_, points_, tf_}) r->set_listener(nullptr);
	}

	nlohmann::json stats() const
	{
		std::lock_guard<std::mutex> l(mutex_);
		nlohmann::json s;
		s["received"] = {{"imu", received_imu_},
		                 {"joint_states", received_joints_},
		                 {"point_clouds", received_clouds_}};
		s["skipped"] = nlohmann::json::object();
		for (const auto& [k, v] : skipped_) s["skipped"][k] = v;
		s["publishers_lost"] = lost_;
		s["publishers_back"] = back_;
		return s;
	}

	int matched() const { return matched_imu_.load() + matched_joints_.load(); }

private:
	enum class Topic
	{
		Imu,
		Joints,
		Points,
		Tf
	};
	struct Listener : fdds::DataReaderListener
	{
		Impl* self;
		Topic topic;
		Listener(Impl* s, Topic t) : self(s), topic(t) {}
		void on_data_available(fdds::DataReader* r) override
		{
			switch (topic)
			{
				case Topic::Imu:
					return self->takeImu(r);
				case Topic::Joints:
					return self->takeJoints(r);
				case Topic::Points:
					return self->takePoints(r);
				case Topic::Tf:
					return self->takeTf(r);
			}
		}
		void on_subscription_matched(fdds::DataReader*,
		                             const fdds::SubscriptionMatchedStatus& s) override
		{
			if (topic == Topic::Imu || topic == Topic::Joints)
				self->matchedChanged(topic == Topic::Imu, s);
		}
	};

	DdsOptions o_;
	double ticks_per_rad_;
	Sink sink_;
	Report report_;
	Listener imu_listener_{this, Topic::Imu}, joint_listener_{this, Topic::Joints};
	Listener points_listener_{this, Topic::Points}, tf_listener_{this, Topic::Tf};
	Participant p_;
	fdds::DataReader *imu_ = nullptr, *joints_ = nullptr, *points_ = nullptr, *tf_ = nullptr;
	std::map<std::string, mrpt::poses::CPose3D> mounts_;  ///< from tf_static, by frame
	/** Clouds whose frame's mounting pose has not arrived yet (at most kMaxWaiting). */
	std::deque<mrpt::obs::CObservationPointCloud::Ptr> waiting_;
	static constexpr std::size_t kMaxWaiting = 32;
	std::size_t received_clouds_ = 0;
	mutable std::mutex mutex_;
	std::size_t received_imu_ = 0, received_joints_ = 0, lost_ = 0, back_ = 0;
	std::map<std::string, std::size_t> skipped_;
	bool said_joints_ = false, ever_matched_[2] = {false, false};
	std::atomic<int> matched_imu_{0}, matched_joints_{0};
	std::optional<mrpt::Clock::time_point> last_joint_stamp_;

	void skip(const std::string& why)
	{
		std::lock_guard<std::mutex> l(mutex_);
		++skipped_[why];
	}

	void matchedChanged(bool imu, const fdds::SubscriptionMatchedStatus& s)
	{
		(imu ? matched_imu_ : matched_joints_) = s.current_count;
		if (s.current_count_change < 0 && s.current_count == 0)
		{
			{
				std::lock_guard<std::mutex> l(mutex_);
				++lost_;
			}
			report_(std::string("sensor publisher lost on ") +
			        (imu ? o_.topic_imu : o_.topic_joints) + ": waiting for it to come back");
		}
		else if (s.current_count_change > 0 && s.current_count == 1)
		{
			bool again;
			{
				std::lock_guard<std::mutex> l(mutex_);
				again = ever_matched_[imu];
				ever_matched_[imu] = true;
				if (again) ++back_;
			}
			if (again)
				report_(std::string("sensor publisher back on ") +
				        (imu ? o_.topic_imu : o_.topic_joints));
		}
	}

	/** Takes every sample waiting on `r`, counts the valid ones in `received` (if given) and
	 *  hands each to `handle`. */
	template <class Msg, class Handle>
	void takeEach(fdds::DataReader* r, std::size_t* received, Handle&& handle)
	{
		Msg m;
		fdds::SampleInfo info;
		while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
		{
			if (!info.valid_data) continue;
			if (received)
			{
				std::lock_guard<std::mutex> l(mutex_);
				++*received;
			}
			handle(m);
		}
	}

	void takeImu(fdds::DataReader* r)
	{
		takeEach<sensor_msgs::msg::dds_::Imu_>(
		    r, &received_imu_,
		    [&](const sensor_msgs::msg::dds_::Imu_& m)
		    {
			    const auto& w = m.angular_velocity();
			    const auto& a = m.linear_acceleration();
			    for (double v : {w.x(), w.y(), w.z(), a.x(), a.y(), a.z()})
				    if (!std::isfinite(v))
				    {
					    return skip("imu_non_finite");
				    }
			    {
				    using namespace mrpt::obs;
				    auto obs = CObservationIMU::Create();
				    obs->sensorLabel = "imu";
				    obs->timestamp = toMrpt(m.header().stamp());
				    obs->set(IMU_WX, w.x()), obs->set(IMU_WY, w.y()), obs->set(IMU_WZ, w.z());
				    obs->set(IMU_X_ACC, a.x()), obs->set(IMU_Y_ACC, a.y()),
				        obs->set(IMU_Z_ACC, a.z());
				    sink_(obs);
			    }
		    });
	}

	void takeTf(fdds::DataReader* r)
	{
		std::vector<mrpt::obs::CObservationPointCloud::Ptr> ready;
		takeEach<tf2_msgs::msg::dds_::TFMessage_>(
		    r, nullptr,
		    [&](const tf2_msgs::msg::dds_::TFMessage_& m)
		    {
			    std::lock_guard<std::mutex> l(mutex_);
			    for (const auto& t : m.transforms())
			    {
				    const auto& tr = t.transform().translation();
				    const auto& q = t.transform().rotation();
				    mounts_[t.child_frame_id()] = mrpt::poses::CPose3D(
				        mrpt::math::CQuaternionDouble(q.w(), q.x(), q.y(), q.z()), tr.x(), tr.y(),
				        tr.z());
			    }
			    for (auto it = waiting_.begin(); it != waiting_.end();)
				    if (auto f = mounts_.find((*it)->sensorLabel); f != mounts_.end())
				    {
					    (*it)->sensorPose = f->second;
					    ready.push_back(*it);
					    it = waiting_.erase(it);
				    }
				    else
					    ++it;
		    });
		for (const auto& c : ready) sink_(c);
	}

	void takePoints(fdds::DataReader* r)
	{
		takeEach<sensor_msgs::msg::dds_::PointCloud2_>(
		    r, &received_clouds_,
		    [&](const sensor_msgs::msg::dds_::PointCloud2_& m)
		    {
			    auto obs = toCloud(m);
			    if (!obs) return;
			    std::optional<mrpt::poses::CPose3D> mount;
			    {
				    std::lock_guard<std::mutex> l(mutex_);
				    if (auto f = mounts_.find(obs->sensorLabel); f != mounts_.end())
					    mount = f->second;
				    else if (waiting_.size() < kMaxWaiting)
				    {
					    waiting_.push_back(obs);  // its tf_static has not arrived yet
					    return;
				    }
			    }
			    if (!mount)
			    {
				    skip("point_clouds_without_tf_static");
				    return;
			    }
			    obs->sensorPose = *mount;
			    sink_(obs);
		    });
	}

	/** x, y, z FLOAT32 fields of a little-endian cloud → CObservationPointCloud (sensor
	 *  frame, sensorPose still to set); nullptr (counted) for another layout. */
	mrpt::obs::CObservationPointCloud::Ptr toCloud(const sensor_msgs::msg::dds_::PointCloud2_& m)
	{
		int off[3] = {-1, -1, -1};
		for (const auto& f : m.fields())
			if (f.name().size() == 1 && f.name()[0] >= 'x' && f.name()[0] <= 'z' &&
			    f.datatype() == 7)
				off[f.name()[0] - 'x'] = static_cast<int>(f.offset());
		const std::size_t n = std::size_t(m.width()) * m.height();
		if (off[0] < 0 || off[1] < 0 || off[2] < 0 || m.is_bigendian() ||
		    m.data().size() < n * m.point_step())
		{
			skip("point_clouds_unsupported_layout");
			return nullptr;
		}
		auto pts = mrpt::maps::CSimplePointsMap::Create();
		pts->reserve(n);
		for (std::size_t i = 0; i < n; ++i)
		{
			float v[3];
			for (int k = 0; k < 3; ++k)
				std::memcpy(&v[k], m.data().data() + i * m.point_step() + off[k], 4);
			pts->insertPoint(v[0], v[1], v[2]);
		}
		auto obs = mrpt::obs::CObservationPointCloud::Create();
		obs->timestamp = toMrpt(m.header().stamp());
		obs->sensorLabel = m.header().frame_id();
		obs->pointcloud = pts;
		return obs;
	}

	void takeJoints(fdds::DataReader* r)
	{
		takeEach<sensor_msgs::msg::dds_::JointState_>(
		    r, &received_joints_,
		    [&](const sensor_msgs::msg::dds_::JointState_& m)
		    {
			    const auto& names = m.name();
			    const auto li =
			        std::find(names.begin(), names.end(), o_.left_joint) - names.begin();
			    const auto ri =
			        std::find(names.begin(), names.end(), o_.right_joint) - names.begin();
			    if (li == long(names.size()) || ri == long(names.size()))
			    {
				    skip("joint_states_without_wheel_joints");
				    bool say;
				    {
					    std::lock_guard<std::mutex> l(mutex_);
					    say = !said_joints_;
					    said_joints_ = true;
				    }
				    if (say)
				    {
					    std::string has;
					    for (const auto& n : names) has += (has.empty() ? "" : ", ") + n;
					    report_("JointState on " + o_.topic_joints + " without the wheel joints '" +
					            o_.left_joint + "' and '" + o_.right_joint +
					            "' (has: " + (has.empty() ? "none" : has) +
					            "); such samples are skipped and counted");
				    }
				    return;
			    }
			    const auto stamp = toMrpt(m.header().stamp());
			    const auto& pos = m.position();
			    const auto& vel = m.velocity();
			    if (pos.size() == names.size())
			    {
				    if (!std::isfinite(pos[li]) || !std::isfinite(pos[ri]))
				    {
					    skip("joint_states_non_finite");
					    return;
				    }
				    auto obs = mrpt::obs::CObservationOdometry::Create();
				    obs->sensorLabel = "odometry";
				    obs->timestamp = stamp;
				    obs->hasEncodersInfo = true;
				    obs->encoderLeftTicks =
				        static_cast<int32_t>(std::llround(pos[li] * ticks_per_rad_));
				    obs->encoderRightTicks =
				        static_cast<int32_t>(std::llround(pos[ri] * ticks_per_rad_));
				    sink_(obs);
			    }
			    else if (vel.size() == names.size())
			    {
				    if (!std::isfinite(vel[li]) || !std::isfinite(vel[ri]))
				    {
					    skip("joint_states_non_finite");
					    return;
				    }
				    const auto prev = last_joint_stamp_;
				    last_joint_stamp_ = stamp;
				    if (!prev || !(stamp > *prev)) return;  // needs an interval
				    auto act = std::make_shared<CActionSkidSteerMovement>();
				    act->timestamp = stamp;
				    act->dt = mrpt::Clock::toDouble(stamp) - mrpt::Clock::toDouble(*prev);
				    act->omega_left = vel[li];
				    act->omega_right = vel[ri];
				    auto acts = mrpt::obs::CActionCollection::Create();
				    acts->insertPtr(act);
				    sink_(acts);
			    }
			    else
				    skip("joint_states_without_positions_or_velocities");
		    });
	}
};

SensorSubscriber::SensorSubscriber(const DdsOptions& o, long ticks, Sink sink, Report report)
    : impl_(std::make_unique<Impl>(o, ticks, std::move(sink), std::move(report)))
{
}
SensorSubscriber::~SensorSubscriber() = default;
nlohmann::json SensorSubscriber::stats() const
{
	return impl_->stats();
}
int SensorSubscriber::matchedPublishers() const
{
	return impl_->matched();
}

}  // namespace skidloc::dds
