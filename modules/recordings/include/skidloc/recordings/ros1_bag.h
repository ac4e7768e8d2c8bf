#pragma once
// A recording from a ROS 1 bag (format 2.0, uncompressed, bz2 or lz4), read with Debian's
// rosbag_storage and the ROS 1 message headers: sensor_msgs/Imu, sensor_msgs/JointState (the
// wheel joints), nav_msgs/Odometry or geometry_msgs/PoseStamped as the reference,
// sensor_msgs/PointCloud2 with its mount from /tf_static (tf2_msgs/TFMessage).

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

#include <string>

namespace skidloc::recordings
{
/** Whether `path` starts with a ROS 1 bag's "#ROSBAG V2.0" line. */
bool isRos1Bag(const std::string& path);

/** Reads the bag; throws io::InputError with one line (a file that is not a bag or is cut
 *  short, a missing topic with the list of the bag's topics, a JointState without the wheel
 *  joints with the list of its joints). */
Recording readRos1Bag(const std::string& path, const ImportOptions& o);

}  // namespace skidloc::recordings
