#include <skidloc/dds/dds_options.h>

#include <skidloc/io/data_dir.h>

#include <cstdlib>
#include <filesystem>

namespace skidloc::dds
{
std::string defaultProfilePath()
{
	return io::findDataFile("config/dds/loopback.xml");
}

int DdsOptions::defaultDomain()
{
	const char* e = std::getenv("ROS_DOMAIN_ID");
	if (!e || !*e) return 0;
	char* end = nullptr;
	const long d = std::strtol(e, &end, 10);
	return (*end == '\0' && d >= 0 && d <= 232) ? static_cast<int>(d) : 0;
}

DdsOptions DdsOptions::fromConfig(const mrpt::containers::yaml& section, const std::string& file)
{
	DdsOptions o;
	if (!section.isNullNode() && section.isMap())
	{
		io::YamlSection y(section, file, "dds");
		o = fromYaml(y);
		if (!o.profile_file.empty() && std::filesystem::path(o.profile_file).is_relative())
			o.profile_file = (std::filesystem::path(file).parent_path() / o.profile_file)
			                     .lexically_normal()
			                     .string();
	}
	return o;
}

DdsOptions DdsOptions::fromYaml(io::YamlSection& y)
{
	DdsOptions o;
	o.profile_file = y.string("profile", o.profile_file);
	o.participant_profile = y.string("participant_profile", o.participant_profile);
	o.domain_id =
	    static_cast<int>(y.integer("domain_id", o.domain_id, io::YamlSection::between(0, 232)));
	o.robot_id = y.string("robot_id", o.robot_id);
	o.odom_frame = y.string("odom_frame", o.odom_frame);
	o.base_frame = y.string("base_frame", o.base_frame);
	o.imu_frame = y.string("imu_frame", o.imu_frame);
	o.left_joint = y.string("left_joint", o.left_joint);
	o.right_joint = y.string("right_joint", o.right_joint);
	o.sensor_queue_depth = static_cast<int>(
	    y.integer("sensor_queue_depth", o.sensor_queue_depth, io::YamlSection::between(1, 1e6)));
	o.fleet_size =
	    static_cast<int>(y.integer("fleet_size", o.fleet_size, io::YamlSection::between(1, 1e6)));
	y.rejectUnknownKeys();
	return o;
}
}  // namespace skidloc::dds
