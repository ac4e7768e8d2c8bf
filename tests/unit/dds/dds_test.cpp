// skidloc's DDS layer in one process, on the loopback profile (ctest runs it in a network
// namespace with only the loopback interface): profiles, ROS 2 names, fleets of alerts,
// sensor conversions and their bad input.

#include <skidloc/dds/sensor_io.h>
#include <skidloc/dds/state_publisher.h>
#include <skidloc/dds/topic_echo.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

namespace
{
using namespace skidloc;
using nlohmann::json;
namespace fs = std::filesystem;

dds::DdsOptions loopback()
{
	dds::DdsOptions o;
	o.profile_file = SKIDLOC_SOURCE_DIR "/config/dds/loopback.xml";
	return o;
}

/** Collects samples from a callback thread. */
template <class T>
struct Inbox
{
	std::mutex m;
	std::condition_variable cv;
	std::vector<T> items;
	void push(const T& t)
	{
		std::lock_guard<std::mutex> l(m);
		items.push_back(t);
		cv.notify_all();
	}
	bool waitFor(std::size_t n, double seconds)
	{
		std::unique_lock<std::mutex> l(m);
		return cv.wait_for(l, std::chrono::duration<double>(seconds),
		                   [&] { return items.size() >= n; });
	}
};

TEST(DdsProfile, MissingOrInvalidProfileIsAClearError)
{
	auto o = loopback();
	o.profile_file = "/nonexistent/profile.xml";
	try
	{
		dds::StatePublisher p(o);
		FAIL();
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("/nonexistent/profile.xml"), std::string::npos);
		EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
	}
	const auto bad =
	    fs::temp_directory_path() / ("skidloc_bad_profile_" + std::to_string(::getpid()) + ".xml");
	std::ofstream(bad) << "<dds><profiles><participant profile_name='x'>";  // truncated
	o.profile_file = bad.string();
	try
	{
		dds::StatePublisher p(o);
		FAIL();
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("does not parse"), std::string::npos) << e.what();
	}
	fs::remove(bad);
}

TEST(DdsNames, RosTopicAndTypeNamesOnTheWire)
{
	// What another participant discovers: ROS 2's rt/ prefix and pkg::msg::dds_::Type_ names.
	dds::StatePublisher pub(loopback());
	dds::SensorSubscriber sub(
	    loopback(), 19150, [](const auto&) {}, [](const auto&) {});
	const auto found = dds::discoverEndpoints(loopback(), 2.0);
	std::set<std::tuple<std::string, std::string, std::string>> s;
	for (const auto& e : found) s.emplace(e.topic, e.type, e.kind);
	EXPECT_TRUE(s.count({"rt/skidloc/odom", "nav_msgs::msg::dds_::Odometry_", "writer"}));
	EXPECT_TRUE(s.count({"rt/skidloc/pose", "geometry_msgs::msg::dds_::PoseStamped_", "writer"}));
	EXPECT_TRUE(
	    s.count({"rt/skidloc/slide_alert", "skidloc_msgs::msg::dds_::SlideAlert_", "writer"}));
	EXPECT_TRUE(s.count({"rt/imu/data", "sensor_msgs::msg::dds_::Imu_", "reader"}));
	EXPECT_TRUE(s.count({"rt/joint_states", "sensor_msgs::msg::dds_::JointState_", "reader"}));
}

TEST(DdsAlerts, LateSubscriberGetsTheCurrentAlertOfEveryRobotOfAFleet)
{
	// 12 robots (more than Fast DDS's default of 10 instances), each with an alert that started
	// and then ended; a subscriber joining afterwards gets one sample per robot: its latest.
	const int robots = 12;
	std::vector<std::unique_ptr<dds::StatePublisher>> pubs;
	for (int i = 0; i < robots; ++i)
	{
		auto o = loopback();
		o.robot_id = "robot_" + std::to_string(i);
		pubs.push_back(std::make_unique<dds::StatePublisher>(o));
		monitor::SlideEvent e;
		e.cause = monitor::SlideCause::S_spike;
		e.severity = monitor::Severity::alert;
		e.start = 1700000000.0 + i;
		e.end = e.start + 0.5;
		e.peak_S = 0.25;
		pubs.back()->publishAlert(e, true);
		pubs.back()->publishAlert(e, false);
	}
	Inbox<json> in;
	dds::TopicEcho echo(loopback(), "alerts", [&](const json& j) { in.push(j); });
	ASSERT_TRUE(in.waitFor(robots, 10.0)) << in.items.size();
	std::this_thread::sleep_for(std::chrono::milliseconds(300));  // nothing more should come
	std::lock_guard<std::mutex> l(in.m);
	EXPECT_EQ(in.items.size(), std::size_t(robots));
	std::set<std::string> ids;
	for (const auto& j : in.items)
	{
		ids.insert(j["robot_id"].get<std::string>());
		EXPECT_FALSE(j["active"].get<bool>());  // the latest state: ended
		EXPECT_NEAR(j["end"].get<double>() - j["start"].get<double>(), 0.5, 1e-6);
	}
	EXPECT_EQ(ids.size(), std::size_t(robots));
}

TEST(DdsSensors, ImuAndEncoderTicksArriveExactlyAndBadSamplesAreCounted)
{
	Inbox<mrpt::serialization::CSerializable::Ptr> in;
	Inbox<std::string> reports;
	dds::SensorSubscriber sub(
	    loopback(), 19150, [&](const auto& o) { in.push(o); },
	    [&](const std::string& r) { reports.push(r); });
	dds::SensorPublisher pub(loopback(), 19150);
	ASSERT_TRUE(pub.waitForSubscribers(10.0));

	const auto t = mrpt::Clock::fromDouble(1700000000.1234567);
	mrpt::obs::CObservationIMU imu;
	imu.timestamp = t;
	imu.set(mrpt::obs::IMU_WZ, 0.5), imu.set(mrpt::obs::IMU_WX, 0), imu.set(mrpt::obs::IMU_WY, 0);
	imu.set(mrpt::obs::IMU_X_ACC, 0.1), imu.set(mrpt::obs::IMU_Y_ACC, -0.2);
	imu.set(mrpt::obs::IMU_Z_ACC, 9.81);
	EXPECT_TRUE(pub.publish(imu));
	mrpt::obs::CObservationOdometry odo;
	odo.timestamp = t;
	odo.hasEncodersInfo = true;
	odo.encoderLeftTicks = 123456789;
	odo.encoderRightTicks = -98765;
	EXPECT_TRUE(pub.publish(odo));
	auto nan_imu = imu;
	nan_imu.set(mrpt::obs::IMU_X_ACC, std::nan(""));
	EXPECT_TRUE(pub.publish(nan_imu));
	ASSERT_TRUE(in.waitFor(2, 10.0));
	ASSERT_TRUE(pub.flush(5.0));
	std::this_thread::sleep_for(std::chrono::milliseconds(200));

	std::lock_guard<std::mutex> l(in.m);
	ASSERT_EQ(in.items.size(), 2u);  // the NaN one skipped
	for (const auto& o : in.items)
	{
		if (auto i = std::dynamic_pointer_cast<mrpt::obs::CObservationIMU>(o))
		{
			EXPECT_EQ(i->timestamp, t);  // to the 100 ns tick
			EXPECT_EQ(i->get(mrpt::obs::IMU_WZ), 0.5);
			EXPECT_EQ(i->get(mrpt::obs::IMU_Y_ACC), -0.2);
		}
		else
		{
			auto w = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(o);
			ASSERT_TRUE(w);
			EXPECT_EQ(w->timestamp, t);
			EXPECT_EQ(w->encoderLeftTicks, 123456789);
			EXPECT_EQ(w->encoderRightTicks, -98765);
		}
	}
	EXPECT_EQ(sub.stats()["skipped"]["imu_non_finite"], 1);
}

TEST(DdsSensors, JointStateWithoutTheWheelJointsIsSaidOnceThenCounted)
{
	auto sub_opt = loopback();
	sub_opt.left_joint = "front_left_wheel";
	sub_opt.right_joint = "front_right_wheel";
	Inbox<mrpt::serialization::CSerializable::Ptr> in;
	Inbox<std::string> reports;
	dds::SensorSubscriber sub(
	    sub_opt, 19150, [&](const auto& o) { in.push(o); },
	    [&](const std::string& r) { reports.push(r); });
	dds::SensorPublisher pub(loopback(), 19150);  // names wheel_left_joint, wheel_right_joint
	ASSERT_TRUE(pub.waitForSubscribers(10.0));
	mrpt::obs::CObservationOdometry odo;
	odo.hasEncodersInfo = true;
	for (int i = 0; i < 5; ++i)
	{
		odo.timestamp = mrpt::Clock::fromDouble(1700000000.0 + 0.02 * i);
		pub.publish(odo);
	}
	ASSERT_TRUE(pub.flush(5.0));
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	EXPECT_EQ(sub.stats()["skipped"]["joint_states_without_wheel_joints"], 5);
	std::lock_guard<std::mutex> l(reports.m);
	std::size_t said = 0;
	for (const auto& r : reports.items) said += r.find("front_left_wheel") != std::string::npos;
	EXPECT_EQ(said, 1u);
	EXPECT_TRUE(in.items.empty());
}
}  // namespace
