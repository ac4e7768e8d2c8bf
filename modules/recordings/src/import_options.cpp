#include <skidloc/recordings/import_options.h>

#include <cmath>

namespace skidloc::recordings
{
namespace
{
template <std::size_t N>
void readColumns(io::YamlSection& y, const std::string& key, std::array<std::string, N>& out)
{
	if (!y.has(key)) return;
	const auto names = y.strings(key);
	if (names.size() != N)
		y.fail(key,
		       "needs " + std::to_string(N) + " column names, got " + std::to_string(names.size()));
	for (std::size_t i = 0; i < N; ++i) out[i] = names[i];
}

double sign(io::YamlSection& y, const std::string& key, double d)
{
	const double s = y.number(key, d, {});
	if (s != 1 && s != -1) y.fail(key, "must be 1 or -1");
	return s;
}

void loadCsv(io::YamlSection y, ImportOptions& o)
{
	if (y.has("time_unit"))
		o.time_scale = timeScaleFromName(y.string("time_unit"), y.keyPath("time_unit"));
	readColumns(y, "imu_columns", o.imu_columns);
	readColumns(y, "wheel_columns", o.wheel_columns);
	y.rejectUnknownKeys();
}

void loadImu(io::YamlSection y, ImportOptions& o)
{
	o.gyro_scale = y.choice<double>("gyro_unit", 1.0, {{"rad/s", 1.0}, {"deg/s", M_PI / 180}});
	o.accel_scale = y.choice<double>("accel_unit", 1.0, {{"m/s2", 1.0}, {"g", 9.80665}});
	if (y.has("frame")) o.imu_frame = frameFromName(y.string("frame"), y.keyPath("frame"));
	y.rejectUnknownKeys();
}

void loadWheels(io::YamlSection y, ImportOptions& o)
{
	if (y.has("unit")) o.wheel_unit = wheelUnitFromName(y.string("unit"), y.keyPath("unit"));
	o.left_sign = sign(y, "left_sign", o.left_sign);
	o.right_sign = sign(y, "right_sign", o.right_sign);
	o.ticks_per_rev = y.integer("ticks_per_rev", o.ticks_per_rev, io::YamlSection::nonNegative());
	o.wheel_radius = y.number("wheel_radius", o.wheel_radius, io::YamlSection::nonNegative());
	if (y.has("left_joints")) o.left_joints = y.strings("left_joints");
	if (y.has("right_joints")) o.right_joints = y.strings("right_joints");
	o.joint_positions = y.boolean("positions", o.joint_positions);
	y.rejectUnknownKeys();
}

void loadBag(io::YamlSection y, ImportOptions& o)
{
	o.imu_topic = y.string("imu_topic", o.imu_topic);
	o.joints_topic = y.string("joints_topic", o.joints_topic);
	o.reference_topic = y.string("reference_topic", o.reference_topic);
	o.cloud_topic = y.string("cloud_topic", o.cloud_topic);
	if (y.has("cloud_pose"))
	{
		o.cloud_pose = y.numbers("cloud_pose");
		if (!o.cloud_pose.empty() && o.cloud_pose.size() != 6)
			y.fail("cloud_pose", "needs 6 numbers [x, y, z, roll, pitch, yaw], got " +
			                         std::to_string(o.cloud_pose.size()));
	}
	o.header_stamps = y.choice<bool>("stamps", o.header_stamps, {{"header", true}, {"bag", false}});
	y.rejectUnknownKeys();
}
}  // namespace

WheelUnit wheelUnitFromName(const std::string& n, const std::string& what)
{
	if (n == "rad/s") return WheelUnit::rad_per_s;
	if (n == "deg/s") return WheelUnit::deg_per_s;
	if (n == "rpm") return WheelUnit::rpm;
	if (n == "m/s") return WheelUnit::rim_m_per_s;
	if (n == "rad") return WheelUnit::rad;
	if (n == "deg") return WheelUnit::deg;
	if (n == "ticks") return WheelUnit::ticks;
	throw io::ConfigError(what + ": wheel unit must be rad/s, deg/s, rpm, m/s (rim speed), rad, " +
	                      "deg or ticks, got '" + n + "'");
}

double timeScaleFromName(const std::string& n, const std::string& what)
{
	if (n == "s") return 1.0;
	if (n == "ms") return 1e-3;
	if (n == "us") return 1e-6;
	if (n == "ns") return 1e-9;
	throw io::ConfigError(what + ": time unit must be s, ms, us or ns, got '" + n + "'");
}

Frame frameFromName(const std::string& n, const std::string& what)
{
	if (n == "flu") return Frame::flu;
	if (n == "frd") return Frame::frd;
	throw io::ConfigError(what + ": frame must be flu (x forward, y left, z up) or frd (x " +
	                      "forward, y right, z down), got '" + n + "'");
}

void ImportOptions::loadFrom(io::YamlSection& y)
{
	if (y.has("csv")) loadCsv(y.section("csv"), *this);
	if (y.has("imu")) loadImu(y.section("imu"), *this);
	if (y.has("wheels")) loadWheels(y.section("wheels"), *this);
	if (y.has("reference"))
	{
		auto r = y.section("reference");
		if (r.has("frame")) reference_frame = frameFromName(r.string("frame"), r.keyPath("frame"));
		r.rejectUnknownKeys();
	}
	if (y.has("bag")) loadBag(y.section("bag"), *this);
	if (y.has("repeats"))
	{
		auto r = y.section("repeats");
		repeats = r.choice<Repeats>(
		    "mode", repeats,
		    {{"auto", Repeats::automatic}, {"drop", Repeats::drop}, {"keep", Repeats::keep}});
		max_hold = r.number("max_hold", max_hold, io::YamlSection::positive());
		r.rejectUnknownKeys();
	}
	y.rejectUnknownKeys();
}

void ImportOptions::validate() const
{
	if (wheel_unit == WheelUnit::ticks && ticks_per_rev <= 0)
		throw io::ConfigError(
		    "wheel unit 'ticks' needs the encoder's ticks per wheel revolution "
		    "(--ticks-per-rev N, or wheels.ticks_per_rev)");
	if (wheel_unit == WheelUnit::rim_m_per_s && !(wheel_radius > 0))
		throw io::ConfigError(
		    "wheel unit 'm/s' (rim speed) needs the wheel radius: --robot robot.yaml, or "
		    "wheels.wheel_radius");
	if (!(time_scale > 0) || !(gyro_scale > 0) || !(accel_scale > 0))
		throw io::ConfigError("time, gyro and accelerometer scales must be > 0");
	if (!cloud_pose.empty() && cloud_pose.size() != 6)
		throw io::ConfigError("the cloud sensor's pose needs 6 numbers: x y z roll pitch yaw");
}

}  // namespace skidloc::recordings
