#pragma once
// How skidloc talks DDS: the profile file, domain, robot id, topic names and frames. Topic
// and type names follow ROS 2's DDS mapping (topic rt/<name>, type <pkg>::msg::dds_::<T>_),
// so ROS 2 nodes on the same domain see ordinary ROS topics. No Fast DDS header here.

#include <skidloc/io/yaml_section.h>

#include <string>

namespace skidloc::dds
{
struct DdsOptions
{
	std::string profile_file;                     ///< Fast DDS XML profiles (default: loopback.xml)
	std::string participant_profile = "skidloc";  ///< <participant profile_name=...>
	int domain_id = defaultDomain();              ///< the DDS domain: $ROS_DOMAIN_ID, else 0
	std::string robot_id = "skidloc";             ///< key of the slide alerts
	std::string odom_frame = "odom", base_frame = "base_link", imu_frame = "imu_link";
	std::string left_joint = "wheel_left_joint", right_joint = "wheel_right_joint";
	std::string topic_odom = "rt/skidloc/odom";
	std::string topic_pose = "rt/skidloc/pose";
	std::string topic_alert = "rt/skidloc/slide_alert";
	std::string topic_calibration = "rt/skidloc/calibration";
	std::string topic_imu = "rt/imu/data";
	std::string topic_joints = "rt/joint_states";
	std::string topic_points = "rt/lidar/points";  ///< sensor_msgs/PointCloud2, sensor frame
	std::string topic_tf_static = "rt/tf_static";  ///< the sensors' mounting poses
	int sensor_queue_depth = 2000;  ///< reliable keep-last depth of the sensor topics
	int fleet_size = 1000;          ///< alert instances (robots) a reader or writer keeps

	/** The keys of a `dds:` YAML section (all optional). */
	static DdsOptions fromYaml(io::YamlSection& y);
	/** A pipeline config's `dds:` section (a null node: none) of `file`: fromYaml(), a
	 *  relative profile path taken relative to the file (as robot: is). profile_file stays
	 *  empty when none is named (defaultProfilePath() is the caller's default). */
	static DdsOptions fromConfig(const mrpt::containers::yaml& section, const std::string& file);
	/** $ROS_DOMAIN_ID if it is a number in [0, 232] (ROS 2's convention), else 0. */
	static int defaultDomain();
};

/** config/dds/loopback.xml of the data folder (io::findDataFile). */
std::string defaultProfilePath();

}  // namespace skidloc::dds
