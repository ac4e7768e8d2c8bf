// `skidloc import`: CSV files or a ROS bag → Recording → checks → X.rawlog (+ X.gt.tum).

#include "import_command.h"

#include "signals.h"

#include <skidloc/dds/ros2_bag.h>
#include <skidloc/io/rawlog_names.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/recordings/csv_recording.h>
#include <skidloc/recordings/rawlog_export.h>
#include <skidloc/recordings/recording_checks.h>
#include <skidloc/recordings/ros1_bag.h>
#include <skidloc/recordings/sample_hold.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
namespace fs = std::filesystem;
using namespace skidloc::recordings;

struct ImportArgs
{
	std::string imu, wheels, dir, bag, gt, out, format, robot;
	// flags that override --format's keys (empty: not given)
	std::string time_unit, gyro_unit, accel_unit, imu_frame, wheel_unit, reference_frame, stamps,
	    repeats;
	std::vector<std::string> imu_columns, wheel_columns, left_joints, right_joints;
	std::vector<double> wheel_signs, cloud_pose;
	std::string imu_topic, joints_topic, reference_topic, cloud_topic;
	long ticks_per_rev = -1;
	double max_hold = -1;
	bool joint_positions = false, json = false, quiet = false;
};

template <std::size_t N>
void columns(const std::vector<std::string>& v, std::array<std::string, N>& out, const char* flag)
{
	if (v.empty()) return;
	if (v.size() != N)
		throw std::runtime_error(std::string(flag) + " needs " + std::to_string(N) + " names");
	std::copy(v.begin(), v.end(), out.begin());
}

/** --format's keys, then the flags given. */
ImportOptions options(const ImportArgs& a, const io::RobotConfig* robot)
{
	ImportOptions o;
	if (robot) o.wheel_radius = robot->wheel_radius;
	if (!a.format.empty())
	{
		io::YamlSection y(io::YamlSection::parseFile(a.format), a.format);
		o.loadFrom(y);
	}
	if (!a.time_unit.empty()) o.time_scale = timeScaleFromName(a.time_unit, "--time-unit");
	columns(a.imu_columns, o.imu_columns, "--imu-columns");
	columns(a.wheel_columns, o.wheel_columns, "--wheel-columns");
	if (!a.gyro_unit.empty()) o.gyro_scale = a.gyro_unit == "deg/s" ? M_PI / 180 : 1.0;
	if (!a.accel_unit.empty()) o.accel_scale = a.accel_unit == "g" ? 9.80665 : 1.0;
	if (!a.imu_frame.empty()) o.imu_frame = frameFromName(a.imu_frame, "--imu-frame");
	if (!a.reference_frame.empty())
		o.reference_frame = frameFromName(a.reference_frame, "--reference-frame");
	if (!a.wheel_unit.empty()) o.wheel_unit = wheelUnitFromName(a.wheel_unit, "--wheel-unit");
	if (a.wheel_signs.size() == 2) o.left_sign = a.wheel_signs[0], o.right_sign = a.wheel_signs[1];
	if (a.ticks_per_rev >= 0) o.ticks_per_rev = a.ticks_per_rev;
	for (auto [flag, field] : {std::pair{&a.imu_topic, &o.imu_topic},
	                           {&a.joints_topic, &o.joints_topic},
	                           {&a.reference_topic, &o.reference_topic},
	                           {&a.cloud_topic, &o.cloud_topic}})
		if (!flag->empty()) *field = *flag;
	if (!a.left_joints.empty()) o.left_joints = a.left_joints;
	if (!a.right_joints.empty()) o.right_joints = a.right_joints;
	if (a.joint_positions) o.joint_positions = true;
	if (!a.cloud_pose.empty()) o.cloud_pose = a.cloud_pose;
	if (!a.stamps.empty()) o.header_stamps = a.stamps == "header";
	if (!a.repeats.empty())
		o.repeats = a.repeats == "drop"   ? ImportOptions::Repeats::drop
		            : a.repeats == "keep" ? ImportOptions::Repeats::keep
		                                  : ImportOptions::Repeats::automatic;
	if (a.max_hold > 0) o.max_hold = a.max_hold;
	o.validate();
	return o;
}

Recording read(const ImportArgs& a, const ImportOptions& o)
{
	if (!a.bag.empty())
	{
		if (!fs::exists(a.bag)) throw std::runtime_error(a.bag + ": no such file or folder");
		Recording r = isRos1Bag(a.bag) ? readRos1Bag(a.bag, o) : dds::readRos2Bag(a.bag, o);
		if (!a.gt.empty()) readReferenceTum(a.gt, o, r);
		return r;
	}
	CsvFiles f{a.imu, a.wheels, a.gt};
	if (!a.dir.empty())
	{
		const fs::path d(a.dir);
		if (f.imu.empty()) f.imu = (d / "imu.csv").string();
		if (f.wheels.empty()) f.wheels = (d / "wheels.csv").string();
		if (f.reference.empty() && fs::exists(d / "gt.tum")) f.reference = (d / "gt.tum").string();
	}
	if (f.imu.empty() || f.wheels.empty())
		throw std::runtime_error("import needs --imu and --wheels (CSV), --dir RUN or --bag");
	return readCsvRecording(f, o);
}

void printSummary(const RecordingReport& rep, const Recording& r, const ExportCounts& n,
                  const std::string& out, const std::string& gt)
{
	const auto held = [](const StreamStats& s)
	{
		const auto it = s.dropped.find("repeats");
		return s.sample_and_hold
		           ? ", sample-and-hold: " +
		                 std::to_string(it == s.dropped.end() ? 0 : it->second) + " repeats dropped"
		           : std::string();
	};
	std::fprintf(stderr, "[import] IMU %zu samples (%.1f Hz%s), wheels %zu (%.1f Hz%s)", n.imu,
	             rep.imu.rate(), held(r.imu_stats).c_str(), r.wheels.size(), rep.wheels.rate(),
	             held(r.wheel_stats).c_str());
	if (n.reference)
		std::fprintf(stderr, ", reference %zu poses (%.1f Hz)", n.reference, rep.reference.rate());
	if (n.clouds) std::fprintf(stderr, ", %zu point clouds", n.clouds);
	std::fprintf(stderr, "; |a| at rest %.2f m/s^2; wrote %s%s\n", rep.rest_accel, out.c_str(),
	             n.reference ? (" and " + gt).c_str() : "");
	for (const auto& w : r.warnings) std::fprintf(stderr, "[import] warning: %s\n", w.c_str());
}

int runImport(const ImportArgs& a)
{
	std::unique_ptr<io::RobotConfig> robot;
	if (!a.robot.empty()) robot = std::make_unique<io::RobotConfig>(io::RobotConfig::load(a.robot));
	const ImportOptions o = options(a, robot.get());
	// Replay takes a coarse encoder's speeds over a window of the stored ticks with robot.yaml's
	// ticks per revolution: the two must be one encoder's.
	if (robot && o.wheel_unit == WheelUnit::ticks &&
	    o.ticks_per_rev != robot->encoder_ticks_per_rev)
		throw std::runtime_error(
		    a.robot + ": encoder_ticks_per_rev " + std::to_string(robot->encoder_ticks_per_rev) +
		    " differs from the recording's " + std::to_string(o.ticks_per_rev) +
		    " ticks per revolution (replay reads the ticks with robot.yaml's)");
	Recording r = read(a, o);
	dropRepeats(r, o);
	const RecordingReport rep = checkRecording(r);
	if (stopRequested().load()) throw ExitCode{130};
	RawlogExport e;
	e.rawlog = a.out;
	e.reference = io::rawlogBase(a.out) + ".gt.tum";
	if (robot) e.geometry = robot->geometry();
	const auto folder = fs::path(a.out).parent_path();
	std::error_code ec;
	if (!folder.empty()) fs::create_directories(folder, ec);
	const ExportCounts n = writeRawlog(r, e);
	if (a.json) std::cout << rep.toJson(r).dump(2) << "\n";
	if (!a.quiet) printSummary(rep, r, n, e.rawlog, e.reference);
	return 0;
}

void addFormatOptions(CLI::App* cmd, ImportArgs& a)
{
	cmd->add_option("--format", a.format,
	                "YAML of columns, units, frames, topics and joints (config/import/format.yaml "
	                "documents every key); the flags below override it");
	cmd->add_option("--time-unit", a.time_unit, "CSV time column: s, ms, us or ns (default s)")
	    ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
	cmd->add_option("--imu-columns", a.imu_columns,
	                "IMU CSV columns for t,gx,gy,gz,ax,ay,az (default those names)")
	    ->delimiter(',');
	cmd->add_option("--wheel-columns", a.wheel_columns,
	                "wheel CSV columns for t,left,right (default t,w_left,w_right)")
	    ->delimiter(',');
	cmd->add_option("--gyro-unit", a.gyro_unit, "rad/s (default) or deg/s")
	    ->check(CLI::IsMember({"rad/s", "deg/s"}));
	cmd->add_option("--accel-unit", a.accel_unit, "m/s2 (default) or g")
	    ->check(CLI::IsMember({"m/s2", "g"}));
	cmd->add_option("--imu-frame", a.imu_frame,
	                "flu (x forward, y left, z up; default) or frd (x forward, y right, z down)")
	    ->check(CLI::IsMember({"flu", "frd"}));
	cmd->add_option("--wheel-unit", a.wheel_unit,
	                "rad/s (default), deg/s, rpm, m/s (rim speed: needs --robot), rad or deg "
	                "(joint angle), ticks (needs --ticks-per-rev)")
	    ->check(CLI::IsMember({"rad/s", "deg/s", "rpm", "m/s", "rad", "deg", "ticks"}));
	cmd->add_option("--wheel-signs", a.wheel_signs,
	                "L,R: -1 for a side whose forward is negative (default 1,1)")
	    ->delimiter(',')
	    ->expected(2);
	cmd->add_option("--ticks-per-rev", a.ticks_per_rev, "encoder ticks per wheel revolution");
	cmd->add_option("--reference-frame", a.reference_frame,
	                "the reference's axes: flu (default) or frd (an FRD body in an NED world)")
	    ->check(CLI::IsMember({"flu", "frd"}));
}

void addBagOptions(CLI::App* cmd, ImportArgs& a)
{
	cmd->add_option("--imu-topic", a.imu_topic,
	                "sensor_msgs/Imu topic (default /imu/data, else the bag's only Imu topic)");
	cmd->add_option("--joints-topic", a.joints_topic,
	                "sensor_msgs/JointState topic (default /joint_states, else the only one)");
	cmd->add_option("--left-joints", a.left_joints,
	                "left wheel joints (default: every joint named *left*; several: averaged)")
	    ->delimiter(',');
	cmd->add_option("--right-joints", a.right_joints, "right wheel joints (default *right*)")
	    ->delimiter(',');
	cmd->add_flag("--joint-positions", a.joint_positions,
	              "take the joints' positions [rad] (speeds over each interval), not velocities");
	cmd->add_option("--reference-topic", a.reference_topic,
	                "nav_msgs/Odometry or geometry_msgs/PoseStamped reference → X.gt.tum");
	cmd->add_option("--cloud-topic", a.cloud_topic, "sensor_msgs/PointCloud2 topic, for mapping");
	cmd->add_option("--cloud-pose", a.cloud_pose,
	                "x,y,z,roll,pitch,yaw of the cloud sensor on the body [m, rad] when the bag "
	                "has no /tf_static for its frame")
	    ->delimiter(',')
	    ->expected(6);
	cmd->add_option("--stamps", a.stamps,
	                "header (default: the messages' stamps) or bag (receive times)")
	    ->check(CLI::IsMember({"header", "bag"}));
}
}  // namespace

void addImportCommand(CLI::App& app)
{
	auto a = std::make_shared<ImportArgs>();
	auto* cmd = app.add_subcommand(
	    "import",
	    "Write a real robot's recording as an MRPT rawlog for replay, calibrate and play: CSV "
	    "files (--imu, --wheels, or a run folder --dir with imu.csv, wheels.csv and gt.tum), a "
	    "ROS 2 bag (rosbag2 sqlite3: a folder with metadata.yaml or a .db3) or a ROS 1 bag "
	    "(.bag). Writes X.rawlog (IMU, wheel speeds as recorded, point clouds) and X.gt.tum from "
	    "a reference. A logger's repeated messages (sample-and-hold) are found, dropped and "
	    "counted. See docs/howto-import.md.");
	cmd->add_option("--imu", a->imu, "IMU CSV (header t,gx,gy,gz,ax,ay,az)");
	cmd->add_option("--wheels", a->wheels, "wheel CSV (header t,w_left,w_right)");
	cmd->add_option("--dir", a->dir, "a run folder holding imu.csv, wheels.csv and gt.tum");
	cmd->add_option("--bag", a->bag, "ROS 2 bag folder or .db3, or ROS 1 .bag");
	cmd->add_option("--gt", a->gt, "reference trajectory (TUM) → X.gt.tum");
	cmd->add_option("--out", a->out, "output rawlog X.rawlog")->required();
	cmd->add_option("--robot", a->robot,
	                "robot.yaml: the wheel radius for --wheel-unit m/s, the geometry stored in "
	                "the wheel actions");
	addFormatOptions(cmd, *a);
	addBagOptions(cmd, *a);
	cmd->add_option("--repeats", a->repeats,
	                "repeated messages: auto (default: dropped where a stream is found held), "
	                "drop or keep")
	    ->check(CLI::IsMember({"auto", "drop", "keep"}));
	cmd->add_option("--max-hold", a->max_hold,
	                "keep one repeat of a held value this often [s] (default 0.25)");
	cmd->add_flag("--json", a->json, "print the import report (rates, counts) as JSON");
	cmd->add_flag("--quiet", a->quiet, "no summary on stderr");
	cmd->callback([a]() { throw ExitCode{runImport(*a)}; });
}

}  // namespace skidloc::app
