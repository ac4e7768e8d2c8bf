// ROS 2 (rosbag2 sqlite3, CDR) and ROS 1 bags written by the test, read back field by field,
// through the rawlog, as replay sees them; and bags that are wrong in the ways real ones are.

#include "../../common/bag_writers.h"
#include "../../common/test_robot.h"
#include "../../common/test_utils.h"
#include "replay_view.h"

#include <skidloc/dds/ros2_bag.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/recordings/rawlog_export.h>
#include <skidloc/recordings/recording_checks.h>
#include <skidloc/recordings/ros1_bag.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace skidloc;
using namespace skidloc::recordings;

namespace
{
/** 2 s of a robot: IMU at 50 Hz, four wheel joints at 10 Hz, a reference at 10 Hz, 2 clouds. */
test::BagContents robotBag()
{
	test::BagContents c;
	for (int i = 0; i < 100; ++i)
	{
		const double t = 1700000000.0 + 0.02 * i;
		c.imu.push_back({t, {0.001 * i, -0.002, 0.01 * i}, {0.1, 0.01 * i, 9.8 + 0.001 * i}});
	}
	for (int k = 0; k < 20; ++k)
	{
		const double t = 1700000000.005 + 0.1 * k;
		c.joints.push_back({t,
		                    {"front_left_wheel", "rear_left_wheel", "front_right_wheel",
		                     "rear_right_wheel", "arm"},
		                    {0.1 * k, 0.1 * k + 0.02, 0.3 * k, 0.3 * k - 0.02, 5.0},
		                    {1.0 + 0.1 * k, 1.2 + 0.1 * k, 3.0, 3.4, 0.0}});
	}
	c.reference_topic = "/ground_truth";
	for (int k = 0; k < 20; ++k)
		c.reference.push_back({1700000000.0 + 0.1 * k,
		                       {0.2 * k, 0.01 * k, 0.0},
		                       {0, 0, std::sin(0.05 * k), std::cos(0.05 * k)}});
	c.cloud_topic = "/lidar/points";
	c.clouds.push_back({1700000000.5, "lidar", {{1, 2, 3}, {4, 5, 6}}});
	c.clouds.push_back({1700000001.5, "lidar", {{-1, 0, 0.5}}});
	c.mounts.push_back({"lidar", {0.1, 0.0, 0.4}, {0, 0, 0, 1}});
	return c;
}

enum class Kind
{
	ros1,
	ros2
};

std::string writeBag(Kind k, const std::string& name, const test::BagContents& c)
{
	static const auto dir = test::freshDir("recordings_bags");
	if (k == Kind::ros1)
	{
		const auto f = (dir / (name + ".bag")).string();
		test::writeRos1Bag(f, c);
		return f;
	}
	const auto d = (dir / name).string();
	test::writeRos2Bag(d, c);
	return d;
}

Recording readBag(Kind k, const std::string& path, const ImportOptions& o)
{
	return k == Kind::ros1 ? readRos1Bag(path, o) : dds::readRos2Bag(path, o);
}

std::string errorOf(Kind k, const std::string& path, const ImportOptions& o = {})
{
	try
	{
		readBag(k, path, o);
	}
	catch (const io::InputError& e)
	{
		return e.what();
	}
	return "";
}

class BagImport : public ::testing::TestWithParam<Kind>
{
};
}  // namespace

TEST_P(BagImport, EveryFieldReachesReplayAndTheReference)
{
	const auto c = robotBag();
	const auto bag = writeBag(GetParam(), "full", c);
	ImportOptions o;
	o.reference_topic = "/ground_truth";
	o.cloud_topic = "/lidar/points";
	const Recording r = readBag(GetParam(), bag, o);
	checkRecording(r);
	const auto dir = test::freshDir("recordings_bags");
	const std::string rawlog = (dir / "full.rawlog").string(), gt = (dir / "full.gt.tum").string();
	const auto n = writeRawlog(r, {rawlog, gt, {}, true});
	EXPECT_EQ(n.imu, 100u);
	EXPECT_EQ(n.wheel_actions, 19u);
	EXPECT_EQ(n.clouds, 2u);
	const auto v = test::replayView(rawlog, test::testRobot());
	ASSERT_EQ(v.imu.size(), 100u);
	for (int i = 0; i < 100; ++i)
	{
		EXPECT_NEAR(v.imu[i].t, c.imu[i].t, 1e-6);
		EXPECT_NEAR((v.imu[i].gyro_body - c.imu[i].gyro).norm(), 0.0, 1e-12);
		EXPECT_NEAR((v.imu[i].accel_body - c.imu[i].accel).norm(), 0.0, 1e-12);
	}
	// the side means of the two wheel joints named *left* / *right*, the arm left out
	ASSERT_EQ(v.wheels.size(), 19u);
	for (int k = 1; k < 20; ++k)
	{
		const auto& w = v.wheels[k - 1];
		EXPECT_NEAR(w.t, c.joints[k].t, 1e-6);
		EXPECT_NEAR(w.dt, 0.1, 1e-6);
		EXPECT_NEAR(w.omega_l, 1.1 + 0.1 * k, 1e-12);
		EXPECT_NEAR(w.omega_r, 3.2, 1e-12);
	}
	ASSERT_EQ(v.clouds.size(), 2u);
	EXPECT_EQ(v.clouds[1]->pointcloud->size(), 1u);
	EXPECT_NEAR(v.clouds[0]->sensorPose.z(), 0.4, 1e-12);  // its mount from /tf_static
	const auto ref = io::readTum(gt);
	ASSERT_EQ(ref.size(), 20u);
	for (int k = 0; k < 20; ++k)
	{
		EXPECT_NEAR(ref[k].t, c.reference[k].t, 1e-6);
		EXPECT_NEAR((ref[k].position - c.reference[k].p).norm(), 0, 1e-6);
		EXPECT_NEAR(std::abs(ref[k].orientation.dot(
		                Eigen::Quaterniond(c.reference[k].q[3], c.reference[k].q[0],
		                                   c.reference[k].q[1], c.reference[k].q[2]))),
		            1.0, 1e-6);
	}
}

TEST_P(BagImport, JointPositionsNamedJointsAndPoseStamped)
{
	auto c = robotBag();
	c.reference_type = "geometry_msgs/PoseStamped";
	const auto bag = writeBag(GetParam(), "positions", c);
	ImportOptions o;
	o.joint_positions = true;
	o.wheel_unit = WheelUnit::rad;
	o.left_joints = {"rear_left_wheel"};
	o.right_joints = {"front_right_wheel"};
	o.reference_topic = "/ground_truth";
	const auto r = readBag(GetParam(), bag, o);
	ASSERT_EQ(r.wheels.size(), 20u);
	EXPECT_EQ(r.wheel_quantity, WheelQuantity::angle);
	EXPECT_NEAR(r.wheels[3].left, 0.32, 1e-12);
	EXPECT_NEAR(r.wheels[3].right, 0.9, 1e-12);
	EXPECT_EQ(r.reference.size(), 20u);
}

TEST_P(BagImport, MissingTopicsAndJointsAreNamedWithWhatTheBagHas)
{
	auto c = robotBag();
	c.imu_topic = "/vectornav/imu";
	c.joints_topic = "/wheels";
	const auto bag = writeBag(GetParam(), "renamed", c);
	// the only Imu and JointState topics are taken when the defaults are absent
	EXPECT_EQ(errorOf(GetParam(), bag), "");
	ImportOptions o;
	o.imu_topic = "/imu/data";
	auto e = errorOf(GetParam(), bag, o);
	EXPECT_NE(e.find("no topic '/imu/data'"), std::string::npos) << e;
	EXPECT_NE(e.find("/vectornav/imu (sensor_msgs/Imu, 100)"), std::string::npos) << e;
	EXPECT_NE(e.find("/wheels (sensor_msgs/JointState, 20)"), std::string::npos) << e;
	o = {};
	o.joints_topic = "/vectornav/imu";
	e = errorOf(GetParam(), bag, o);
	EXPECT_NE(e.find("is sensor_msgs/Imu, not sensor_msgs/JointState"), std::string::npos) << e;
	o = {};
	o.left_joints = {"left_front"};
	e = errorOf(GetParam(), bag, o);
	EXPECT_NE(e.find("without the left wheel joints 'left_front'"), std::string::npos) << e;
	EXPECT_NE(e.find("front_left_wheel, rear_left_wheel, front_right_wheel"), std::string::npos)
	    << e;
	o = {};
	o.reference_topic = "/odom";
	e = errorOf(GetParam(), bag, o);
	EXPECT_NE(e.find("no topic '/odom'"), std::string::npos) << e;
	o = {};
	o.cloud_topic = "/lidar/points";
	c.mounts.clear();
	const auto unmounted = writeBag(GetParam(), "unmounted", c);
	e = errorOf(GetParam(), unmounted, o);
	EXPECT_NE(e.find("point clouds in frame 'lidar'"), std::string::npos) << e;
	EXPECT_NE(e.find("--cloud-pose"), std::string::npos) << e;
	o.cloud_pose = {0, 0, 0.3, 0, 0, 0};
	EXPECT_EQ(errorOf(GetParam(), unmounted, o), "");
}

INSTANTIATE_TEST_SUITE_P(Ros1AndRos2, BagImport, ::testing::Values(Kind::ros1, Kind::ros2),
                         [](const auto& i) { return i.param == Kind::ros1 ? "ros1" : "ros2"; });

TEST(Ros2Bag, TruncatedOrForeignFilesAreOneClearError)
{
	const auto dir = test::freshDir("recordings_bags_bad");
	const auto db3 = test::writeRos2Bag((dir / "good").string(), robotBag());
	// cut to a third: the header survives, the pages do not
	std::string bytes = test::slurp(db3);
	const auto cut = (dir / "cut.db3").string();
	std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
	std::string e;
	try
	{
		dds::readRos2Bag(cut, {});
	}
	catch (const io::InputError& x)
	{
		e = x.what();
	}
	EXPECT_NE(e.find(cut), std::string::npos) << e;
	EXPECT_NE(e.find("truncated or damaged"), std::string::npos) << e;
	const auto text = (dir / "notes.db3").string();
	std::ofstream(text) << "not a database\n";
	e.clear();
	try
	{
		dds::readRos2Bag(text, {});
	}
	catch (const io::InputError& x)
	{
		e = x.what();
	}
	EXPECT_NE(e.find("not a rosbag2 sqlite3 file"), std::string::npos) << e;
	e.clear();
	try
	{
		readRos1Bag(text, {});
	}
	catch (const io::InputError& x)
	{
		e = x.what();
	}
	EXPECT_NE(e.find("not a ROS 1 bag"), std::string::npos) << e;
}
