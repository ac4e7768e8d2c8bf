#pragma once
// What ROS 1 and ROS 2 bags share once their messages are decoded: choosing topics, the
// wheel joints of a sensor_msgs/JointState, point clouds and their mounts, and putting each
// stream in time order. The readers (ros1_bag.h, dds/ros2_bag.h) decode; this file decides.

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

#include <mrpt/poses/CPose3D.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skidloc::recordings
{
struct TopicInfo
{
	std::string name, type;  ///< type as the bag names it (sensor_msgs/Imu, sensor_msgs/msg/Imu)
	std::size_t messages = 0;
};

/** "sensor_msgs/msg/Imu" and "sensor_msgs/Imu" alike → "sensor_msgs/Imu". */
std::string plainType(const std::string& type);

/** The topic to read for `what`: `wanted` if given (it must exist, with one of `types`), else
 *  `preferred` if the bag has it with such a type, else the bag's only topic of those types;
 *  "" when there is none and the stream is optional. Errors name the bag and list its topics. */
std::string chooseTopic(const std::vector<TopicInfo>& topics, const std::string& wanted,
                        const std::string& preferred, const std::vector<std::string>& types,
                        const std::string& what, const std::string& bag, bool required);

/** One sensor_msgs/JointState, decoded. */
struct JointSample
{
	double t = 0;
	const std::vector<std::string>* names = nullptr;
	const std::vector<double>* position = nullptr;
	const std::vector<double>* velocity = nullptr;
};

/** The wheel joints of each side (ImportOptions::left_joints, right_joints, or the joints
 *  named *left* / *right*), found in the first message and looked up again whenever the
 *  names change. A message without them is an error listing the joints it has. */
class JointSelector
{
public:
	JointSelector(const ImportOptions& o, std::string topic);
	/** The side means (velocities, or positions with ImportOptions::joint_positions) in
	 *  the options' unit; nullopt, counted in `st`, for a non-finite value. */
	std::optional<WheelRecord> wheels(const JointSample& m, StreamStats& st);

private:
	const ImportOptions& o_;
	std::string topic_;
	std::vector<std::string> names_;  ///< of the last message (its indices are cached)
	std::vector<std::size_t> left_, right_;
	void resolve(const std::vector<std::string>& names);
};

/** One sensor_msgs/PointCloud2, decoded. */
struct CloudSample
{
	double t = 0;
	std::string frame;
	struct Field
	{
		std::string name;
		std::uint32_t offset = 0;
		std::uint8_t datatype = 0;  ///< 7: FLOAT32
	};
	std::vector<Field> fields;
	std::uint32_t point_step = 0;
	std::size_t points = 0;  ///< width × height
	bool big_endian = false;
	const std::vector<std::uint8_t>* data = nullptr;
};

/** x, y, z FLOAT32 fields of a little-endian cloud → CObservationPointCloud in the sensor
 *  frame (sensorLabel: the frame id; sensorPose still to set); nullptr for another layout. */
mrpt::obs::CObservationPointCloud::Ptr cloudObservation(const CloudSample& m);

/** Sensor mounts from /tf_static (child frame → its pose in the parent, taken as the body). */
using Mounts = std::map<std::string, mrpt::poses::CPose3D>;

/** Gives each cloud its sensor pose (the mount of its frame, else ImportOptions::cloud_pose)
 *  or throws naming the frame and the topic. */
void mountClouds(Recording& r, const Mounts& mounts, const ImportOptions& o,
                 const std::string& topic);

/** Sorts each stream by time (bags hold messages in arrival order; header stamps may run
 *  out of order across publishers), counting the records out of order (StreamStats::
 *  reordered) and dropping those of a time already seen (dropped["same_time"]). */
void putInTimeOrder(Recording& r);

}  // namespace skidloc::recordings
