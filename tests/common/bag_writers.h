#pragma once
// Test helpers that write the recordings a robot makes, so that `skidloc import` is tested on
// files whose every value the test knows: ROS 2 bags (rosbag2's sqlite3 tables, CDR bytes from
// the ROS 2 types of modules/dds/idl) and ROS 1 bags (rosbag_storage).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::test
{
struct BagImu
{
	double t;
	Eigen::Vector3d gyro, accel;
};
struct BagJoints
{
	double t;
	std::vector<std::string> names;
	std::vector<double> position, velocity;
};
struct BagPose
{
	double t;
	Eigen::Vector3d p;
	Eigen::Vector4d q;  ///< x, y, z, w
};
struct BagCloud
{
	double t;
	std::string frame;
	std::vector<std::array<float, 3>> points;
};
struct BagMount
{
	std::string child;
	Eigen::Vector3d p;
	Eigen::Vector4d q;  ///< x, y, z, w
};

/** One recording, in either bag format. Topics: as named when added. */
struct BagContents
{
	std::string imu_topic = "/imu/data", joints_topic = "/joint_states";
	std::string reference_topic, reference_type = "nav_msgs/Odometry";  ///< or PoseStamped
	std::string cloud_topic;
	std::vector<BagImu> imu;
	std::vector<BagJoints> joints;
	std::vector<BagPose> reference;
	std::vector<BagCloud> clouds;
	std::vector<BagMount> mounts;  ///< on /tf_static
};

/** A rosbag2 folder `dir` (metadata.yaml and dir/<name>_0.db3); returns the .db3 path. */
std::string writeRos2Bag(const std::string& dir, const BagContents& c);
/** A ROS 1 bag file. */
void writeRos1Bag(const std::string& file, const BagContents& c);

}  // namespace skidloc::test
