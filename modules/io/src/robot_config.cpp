#include <skidloc/io/robot_config.h>

namespace skidloc::io
{
RobotConfig RobotConfig::fromYaml(YamlSection& y)
{
	const auto pos = YamlSection::positive();
	RobotConfig c;
	c.wheel_radius = y.number("wheel_radius", pos);
	c.track_width = y.number("track_width", pos);
	c.wheelbase = y.number("wheelbase", pos);
	c.mass = y.number("mass", pos);
	c.yaw_inertia = y.number("yaw_inertia", pos);
	c.encoder_ticks_per_rev = y.integer("encoder_ticks_per_rev", pos);

	YamlSection imu = y.section("imu");
	const auto lever = YamlSection::between(-10.0, 10.0);
	c.imu_position = {imu.number("x", lever), imu.number("y", lever), imu.number("z", lever)};
	imu.rejectUnknownKeys();

	if (y.has("s_model"))
	{
		c.s_model_fitted = true;
		YamlSection s = y.section("s_model");
		c.s_model.a1 = s.number("a1", pos);
		c.s_model.a2 = s.number("a2", YamlSection::nonNegative());
		c.s_model.a3 = s.number("a3", pos);
		s.rejectUnknownKeys();
	}
	c.mass_centre_x =
	    y.number("mass_centre_x", 0.0, YamlSection::between(-0.5 * c.wheelbase, 0.5 * c.wheelbase));
	c.max_wheel_speed = y.number("max_wheel_speed", c.max_wheel_speed, pos);

	y.rejectUnknownKeys();
	return c;
}

RobotConfig RobotConfig::load(const std::string& file)
{
	YamlSection root(YamlSection::parseFile(file), file);
	return fromYaml(root);
}

dynamics::RobotDynamicsParams RobotConfig::dynamicsParams() const
{
	dynamics::RobotDynamicsParams p;
	p.wheel_radius = wheel_radius;
	p.track_width = track_width;
	p.wheelbase = wheelbase;
	p.mass = mass;
	p.yaw_inertia = yaw_inertia;
	p.mass_centre_x = mass_centre_x;
	return p;
}

}  // namespace skidloc::io
