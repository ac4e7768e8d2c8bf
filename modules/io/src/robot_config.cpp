#include <skidloc/io/robot_config.h>

#include <cstdio>

namespace skidloc::io
{
RobotConfig RobotConfig::fromYaml(YamlSection& y)
{
	// Physically sensible ranges (config/robot.yaml states them): anything a wheeled ground
	// robot can be, from a toy to a tractor, and nothing that overflows the models.
	using S = YamlSection;
	const auto sensible = [](double lo, double hi)
	{
		return [lo, hi](double v) {
			return v > 0 ? S::between(lo, hi)(v)
			             : "must be > 0, " + S::between(lo, hi)(v).substr(5);
		};
	};
	RobotConfig c;
	c.wheel_radius = y.number("wheel_radius", sensible(0.01, 2));
	c.track_width = y.number("track_width", sensible(0.05, 10));
	c.wheelbase = y.number("wheelbase", sensible(0.02, 10));
	c.mass = y.number("mass", sensible(0.1, 1e4));
	c.yaw_inertia = y.number("yaw_inertia", sensible(1e-4, 1e5));
	c.encoder_ticks_per_rev = y.integer("encoder_ticks_per_rev", sensible(1, 1e8));

	YamlSection imu = y.section("imu");
	const auto lever = S::between(-10.0, 10.0);
	c.imu_position = {imu.number("x", lever), imu.number("y", lever), imu.number("z", lever)};
	imu.rejectUnknownKeys();

	if (y.has("s_model"))
	{
		c.s_model_fitted = true;
		YamlSection s = y.section("s_model");
		c.s_model.a1 = s.number("a1", sensible(1e-4, 1));
		c.s_model.a2 = s.number("a2", S::between(0, 1e3));
		c.s_model.a3 = s.number("a3", sensible(1e-4, 1e3));
		s.rejectUnknownKeys();
	}
	c.mass_centre_x =
	    y.number("mass_centre_x", 0.0, S::between(-0.5 * c.wheelbase, 0.5 * c.wheelbase));
	c.max_wheel_speed = y.number("max_wheel_speed", c.max_wheel_speed, sensible(0.1, 500));
	// A skid-steered robot's wheels slip sideways in a turn: W_e is W to about 2.5 W.
	if (y.has("effective_track_width"))
		c.effective_track_width = y.number(
		    "effective_track_width",
		    sensible(kTrackMultiplierMin * c.track_width, kTrackMultiplierMax * c.track_width));

	y.rejectUnknownKeys();
	return c;
}

RobotConfig RobotConfig::load(const std::string& file)
{
	YamlSection root(YamlSection::parseFile(file), file);
	return fromYaml(root);
}

std::string RobotConfig::toYaml(const std::string& header) const
{
	// The header is added as a string: a long comment block (calibrate's warnings) must not
	// cut the keys short in a fixed buffer.
	char b[2048];
	std::snprintf(
	    b, sizeof b,
	    "wheel_radius: %.9g          # r [m], effective wheel radius; in [0.01, 2]\n"
	    "track_width: %.9g           # W [m], between the wheel centre lines; in [0.05, 10]\n"
	    "wheelbase: %.9g             # L [m], between the axles; in [0.02, 10]\n"
	    "mass: %.9g                  # m [kg]; in [0.1, 10000]\n"
	    "yaw_inertia: %.9g           # I_G [kg m^2] about G; in [0.0001, 100000]\n"
	    "mass_centre_x: %.9g         # x of the mass centre ahead of G [m]; in [-L/2, L/2]\n"
	    "max_wheel_speed: %.9g       # motor limit [rad/s]; in [0.1, 500]\n"
	    "encoder_ticks_per_rev: %ld  # encoder ticks per wheel revolution; integer in [1, 1e8]\n"
	    "imu:                        # IMU location (x_M, y_M, z_M) in B [m], each in [-10, 10]\n"
	    "  x: %.9g\n  y: %.9g\n  z: %.9g\n",
	    wheel_radius, track_width, wheelbase, mass, yaw_inertia, mass_centre_x, max_wheel_speed,
	    encoder_ticks_per_rev, imu_position.x(), imu_position.y(), imu_position.z());
	std::string out = header + b;
	if (effective_track_width > 0)
	{
		std::snprintf(b, sizeof b,
		              "effective_track_width: %.9g # W_e [m]: r (w_R - w_L)/W_e is the yaw rate "
		              "(wheel odometry); in [W/2, 5 W]\n",
		              effective_track_width);
		out += b;
	}
	if (s_model_fitted)
	{
		std::snprintf(
		    b, sizeof b,
		    "s_model:                    # eq. (10): S_hat(gamma) = a1/(a2 |gamma| + a3)\n"
		    "  a1: %.9g                  # [m], in [0.0001, 1] (normalisation)\n"
		    "  a2: %.9g                  # [-], in [0, 1000]\n"
		    "  a3: %.9g                  # [-], in [0.0001, 1000]\n",
		    s_model.a1, s_model.a2, s_model.a3);
		out += b;
	}
	return out;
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
