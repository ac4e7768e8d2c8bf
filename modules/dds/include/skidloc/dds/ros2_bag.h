#pragma once
// A recording from a ROS 2 bag in rosbag2's sqlite3 storage (a folder with metadata.yaml and
// *.db3 files, or one .db3 file), its CDR messages decoded with the ROS 2 types of idl/
// (sensor_msgs/Imu, JointState, PointCloud2, nav_msgs/Odometry, geometry_msgs/PoseStamped,
// tf2_msgs/TFMessage on /tf_static for the clouds' mounts). No ROS 2 installation is needed.

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

#include <string>

namespace skidloc::dds
{
/** A folder holding metadata.yaml or *.db3, or a file that starts as an SQLite database. */
bool isRos2Bag(const std::string& path);

/** Reads the bag; throws io::InputError with one line naming the file and, where it applies,
 *  the topic and message (not a bag, a file cut short, a topic missing — with the list of the
 *  bag's topics —, a JointState without the wheel joints — with the list of its joints —, a
 *  message that is not CDR of its type). */
recordings::Recording readRos2Bag(const std::string& path, const recordings::ImportOptions& o);

}  // namespace skidloc::dds
