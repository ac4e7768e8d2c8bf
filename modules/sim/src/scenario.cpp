#include <skidloc/sim/scenario.h>

#include <skidloc/io/data_dir.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace skidloc::sim
{
using io::YamlSection;

namespace
{
constexpr double kRpm = 2.0 * M_PI / 60.0;

dynamics::FrictionCurve loadCurve(YamlSection s, const dynamics::FrictionCurve& def)
{
	dynamics::FrictionCurve c = def;
	c.K = s.number("K", c.K, YamlSection::nonNegative());
	c.lambda_m = s.number("lambda_m", c.lambda_m, YamlSection::between(1e-6, 0.999));
	c.alpha = s.number("alpha", c.alpha, YamlSection::between(0.0, 1.0));
	s.rejectUnknownKeys();
	return c;
}

/** `[[x, y], ...]` */
std::vector<Eigen::Vector2d> loadPoints(YamlSection& s, const std::string& key)
{
	std::vector<Eigen::Vector2d> pts;
	const auto node = s.node(key);
	if (!node.isSequence()) s.fail(key, "expected a list of [x, y] vertices");
	for (const auto& item : node.asSequence())
	{
		if (!item.isSequence() || item.asSequence().size() != 2)
			s.fail(key, "each vertex must be a list [x, y]");
		const auto& xy = item.asSequence();
		try
		{
			if (!xy[0].isScalar() || !xy[1].isScalar()) throw std::invalid_argument("not a number");
			pts.emplace_back(std::stod(xy[0].as<std::string>()),
			                 std::stod(xy[1].as<std::string>()));
		}
		catch (const std::exception&)
		{
			s.fail(key, "vertex coordinates must be numbers");
		}
		if (!pts.back().allFinite() || pts.back().cwiseAbs().maxCoeff() > 1e5)
			s.fail(key, "vertex coordinates must be finite numbers within 1e5 m");
	}
	return pts;
}

Eigen::Vector3d vec3(YamlSection& s, const std::string& key)
{
	const auto v = s.numbers(key, 3);
	return {v[0], v[1], v[2]};
}

/** A number for all three axes, or a list [x, y, z], each passing `check`. */
Eigen::Vector3d perAxis(YamlSection& s, const std::string& key, const Eigen::Vector3d& def,
                        const YamlSection::Check& check)
{
	if (!s.has(key)) return def;
	if (!s.node(key).isSequence()) return Eigen::Vector3d::Constant(s.number(key, check));
	const Eigen::Vector3d v = vec3(s, key);
	for (int k = 0; k < 3; ++k)
		if (const std::string err = check(v[k]); !err.empty()) s.fail(key, err);
	return v;
}

void loadCommands(YamlSection& root, Scenario& sc, const YamlSection::Check& speed)
{
	if (root.has("commands") == root.has("random_drive"))
		root.fail("commands", "give exactly one of 'commands' and 'random_drive'");
	if (root.has("commands"))
	{
		double prev_t = -1;
		for (auto k : root.sections("commands"))
		{
			CommandKeyframe c;
			c.t = k.number("t", YamlSection::nonNegative());
			if (c.t <= prev_t) k.fail("t", "keyframe times must increase");
			prev_t = c.t;
			c.omega_l = k.number("left_rpm", speed) * kRpm;
			c.omega_r = k.number("right_rpm", speed) * kRpm;
			k.rejectUnknownKeys();
			sc.commands.push_back(c);
		}
		if (sc.commands.empty()) root.fail("commands", "needs at least one keyframe");
		return;
	}
	sc.random = true;
	YamlSection r = root.section("random_drive");
	auto& d = sc.random_drive;
	d.segment = r.number("segment", d.segment, YamlSection::positive());
	d.ramp = r.number("ramp", d.ramp, YamlSection::nonNegative());
	d.min_rpm = r.number("min_rpm", d.min_rpm, speed);
	d.max_rpm = r.number("max_rpm", d.max_rpm, speed);
	d.max_difference_rpm =
	    r.number("max_difference_rpm", d.max_difference_rpm, YamlSection::nonNegative());
	if (d.min_rpm > d.max_rpm) r.fail("min_rpm", "must not exceed max_rpm");
	if (d.ramp >= d.segment) r.fail("ramp", "must be shorter than segment");
	d.standstill = r.number("standstill", d.standstill, YamlSection::nonNegative());
	r.rejectUnknownKeys();
}

void loadTerrain(YamlSection t, Scenario& sc)
{
	if (t.has("materials"))
		for (auto m : t.sections("materials"))
		{
			const std::string name = m.string("name");
			const auto& known = sc.terrain.materials();
			dynamics::TerrainMaterial mat =
			    known.count(name) ? known.at(name) : dynamics::TerrainMaterial{};
			mat.name = name;
			if (m.has("longitudinal"))
				mat.longitudinal = loadCurve(m.section("longitudinal"), mat.longitudinal);
			if (m.has("lateral")) mat.lateral = loadCurve(m.section("lateral"), mat.lateral);
			mat.rolling_resistance =
			    m.number("rolling_resistance", mat.rolling_resistance, YamlSection::between(0, 1));
			m.rejectUnknownKeys();
			sc.terrain.setMaterial(mat);
		}
	try
	{
		sc.terrain.setDefault(t.string("default", "concrete"));
	}
	catch (const std::invalid_argument& e)
	{
		t.fail("default", e.what());
	}
	if (t.has("regions"))
		for (auto r : t.sections("regions"))
		{
			TerrainRegion reg;
			reg.material = r.string("material");
			reg.polygon = loadPoints(r, "polygon");
			r.rejectUnknownKeys();
			try
			{
				sc.terrain.addRegion(reg);
			}
			catch (const std::invalid_argument& e)
			{
				r.fail("polygon", e.what());
			}
		}
	t.rejectUnknownKeys();
}

void loadWorld(YamlSection w, Scenario& sc)
{
	if (w.boolean("ground", true)) sc.world.planes.push_back(Plane{});
	if (w.has("boxes"))
		for (auto b : w.sections("boxes"))
		{
			Box box{vec3(b, "min"), vec3(b, "max")};
			if (!(box.min.array() < box.max.array()).all())
				b.fail("max", "must exceed min on every axis");
			b.rejectUnknownKeys();
			sc.world.boxes.push_back(box);
		}
	w.rejectUnknownKeys();
}

IcrMaterial loadIcrMaterial(YamlSection& m, IcrMaterial k)
{
	const auto pos = YamlSection::positive();
	k.icr_left = m.number("icr_left", k.icr_left, YamlSection::between(0.5, 10));
	k.icr_right = m.number("icr_right", k.icr_right, YamlSection::between(0.5, 10));
	k.icr_x = m.number("icr_x", k.icr_x, YamlSection::between(-2, 2));
	k.turn_gain = m.number("turn_gain", k.turn_gain, YamlSection::between(0, 10));
	k.variation = m.number("variation", k.variation, YamlSection::between(0, 0.5));
	k.icr_x_variation = m.number("icr_x_variation", k.icr_x_variation, YamlSection::between(0, 1));
	k.variation_time = m.number("variation_time", k.variation_time, pos);
	k.drift_speed = m.number("drift_speed", k.drift_speed, YamlSection::between(0, 5));
	k.drift_direction =
	    m.number("drift_direction_deg", k.drift_direction * 180 / M_PI, {}) * M_PI / 180;
	return k;
}

void loadKinematicIcr(YamlSection k, Scenario& sc)
{
	auto& p = sc.kinematic_icr;
	p.response_time = k.number("response_time", p.response_time, YamlSection::between(1e-3, 5));
	if (k.has("defaults"))
	{
		YamlSection d = k.section("defaults");
		p.defaults = loadIcrMaterial(d, p.defaults);
		d.rejectUnknownKeys();
	}
	if (k.has("materials"))
		for (auto m : k.sections("materials"))
		{
			const std::string name = m.string("name");
			if (!sc.terrain.materials().count(name))
				m.fail("name", "unknown terrain material '" + name + "'");
			p.materials[name] = loadIcrMaterial(m, p.defaults);
			m.rejectUnknownKeys();
		}
	k.rejectUnknownKeys();
}

void loadSensors(YamlSection s, SensorSuite& su)
{
	const auto pos = YamlSection::positive(), nonneg = YamlSection::nonNegative();
	if (s.has("imu"))
	{
		YamlSection i = s.section("imu");
		auto& m = su.imu;
		m.rate = i.number("rate", m.rate, pos);
		m.accel_noise_density = i.number("accel_noise_density", m.accel_noise_density, nonneg);
		m.gyro_noise_density = i.number("gyro_noise_density", m.gyro_noise_density, nonneg);
		m.accel_bias_sigma = i.number("accel_bias_sigma", m.accel_bias_sigma, nonneg);
		m.gyro_bias_sigma = perAxis(i, "gyro_bias_sigma", m.gyro_bias_sigma, nonneg);
		m.accel_bias_walk = i.number("accel_bias_walk", m.accel_bias_walk, nonneg);
		m.gyro_bias_walk = i.number("gyro_bias_walk", m.gyro_bias_walk, nonneg);
		i.rejectUnknownKeys();
	}
	if (s.has("wheels"))
	{
		YamlSection w = s.section("wheels");
		su.wheels.rate = w.number("rate", su.wheels.rate, pos);
		su.wheels.actions = w.boolean("actions", su.wheels.actions);
		w.rejectUnknownKeys();
	}
	if (s.has("lidar"))
	{
		YamlSection l = s.section("lidar");
		auto& m = su.lidar;
		m.enabled = l.boolean("enabled", m.enabled);
		m.rate = l.number("rate", m.rate, pos);
		m.beams = static_cast<int>(l.integer("beams", m.beams, YamlSection::between(1, 128)));
		m.vertical_min_deg =
		    l.number("vertical_min_deg", m.vertical_min_deg, YamlSection::between(-90, 90));
		m.vertical_max_deg =
		    l.number("vertical_max_deg", m.vertical_max_deg, YamlSection::between(-90, 90));
		m.horizontal_resolution_deg =
		    l.number("horizontal_resolution_deg", m.horizontal_resolution_deg,
		             YamlSection::between(0.01, 90));
		m.max_range = l.number("max_range", m.max_range, pos);
		m.range_noise = l.number("range_noise", m.range_noise, nonneg);
		if (l.has("mount_xyz")) m.mount_xyz = vec3(l, "mount_xyz");
		m.mount_yaw = l.number("mount_yaw", m.mount_yaw, {});
		if (m.vertical_min_deg > m.vertical_max_deg)
			l.fail("vertical_min_deg", "must not exceed vertical_max_deg");
		l.rejectUnknownKeys();
	}
	if (s.has("lidar2d"))
	{
		YamlSection l = s.section("lidar2d");
		auto& m = su.lidar2d;
		m.enabled = l.boolean("enabled", m.enabled);
		m.rate = l.number("rate", m.rate, pos);
		m.beams = static_cast<int>(l.integer("beams", m.beams, YamlSection::between(2, 10000)));
		m.fov_deg = l.number("fov_deg", m.fov_deg, YamlSection::between(1, 360));
		m.max_range = l.number("max_range", m.max_range, pos);
		m.range_noise = l.number("range_noise", m.range_noise, nonneg);
		if (l.has("mount_xyz")) m.mount_xyz = vec3(l, "mount_xyz");
		l.rejectUnknownKeys();
	}
	if (s.has("ground_truth"))
	{
		YamlSection g = s.section("ground_truth");
		su.ground_truth.rate = g.number("rate", su.ground_truth.rate, pos);
		su.ground_truth.resolution = g.number("resolution", su.ground_truth.resolution, nonneg);
		g.rejectUnknownKeys();
	}
	s.rejectUnknownKeys();
}
}  // namespace

std::string Scenario::resolve(const std::string& n)
{
	const bool is_path = n.find('/') != std::string::npos ||
	                     (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0);
	return is_path ? n : io::findDataFile("config/scenarios/" + n + ".yaml");
}

Scenario Scenario::load(const std::string& file, const io::RobotConfig& robot)
{
	Scenario sc;
	sc.file = file;
	YamlSection root(YamlSection::parseFile(file), file);
	sc.name = root.string("name", std::filesystem::path(file).stem().string());
	root.string("description", "");
	// A day of data at most (the rawlog grows by about 1.5 MB per minute).
	sc.duration = root.number(
	    "duration", [](double v)
	    { return v > 0 ? (v <= 86400 ? "" : "must be at most 86400") : "must be > 0"; });
	sc.dynamics_rate =
	    root.number("dynamics_rate", sc.dynamics_rate, YamlSection::between(100, 100000));
	if (root.has("start"))
	{
		YamlSection s = root.section("start");
		// Within the world a scenario can describe (float maps, TUM with 6 decimals).
		const auto world = YamlSection::between(-1e5, 1e5);
		sc.start_x = s.number("x", 0.0, world);
		sc.start_y = s.number("y", 0.0, world);
		sc.start_yaw = s.number("yaw", 0.0, YamlSection::between(-100, 100));
		s.rejectUnknownKeys();
	}
	const YamlSection::Check speed = [&](double rpm)
	{
		return std::abs(rpm * kRpm) <= robot.max_wheel_speed
		           ? std::string()
		           : "exceeds the robot's max_wheel_speed (" +
		                 std::to_string(static_cast<int>(robot.max_wheel_speed / kRpm)) + " rpm)";
	};
	loadCommands(root, sc, speed);
	if (root.has("terrain")) loadTerrain(root.section("terrain"), sc);
	if (root.has("world"))
		loadWorld(root.section("world"), sc);
	else
		sc.world.planes.push_back(Plane{});
	if (root.has("sensors")) loadSensors(root.section("sensors"), sc.sensors);
	const std::string model = root.string("model", "dynamics");
	if (model == "kinematic_icr")
		sc.model = Scenario::Model::kinematic_icr;
	else if (model != "dynamics")
		root.fail("model", "must be 'dynamics' or 'kinematic_icr', got '" + model + "'");
	if (root.has("kinematic_icr"))
	{
		if (sc.model != Scenario::Model::kinematic_icr)
			root.fail("kinematic_icr", "only with 'model: kinematic_icr'");
		loadKinematicIcr(root.section("kinematic_icr"), sc);
	}
	if (root.has("mismatch")) sc.mismatch = Mismatch::load(root.section("mismatch"));
	sc.slide_merge_gap =
	    root.number("slide_merge_gap", sc.slide_merge_gap, YamlSection::nonNegative());
	root.rejectUnknownKeys();
	return sc;
}

void Scenario::prepare(unsigned long seed)
{
	if (!random) return;
	// Piecewise-constant wheel speeds with linear ramps, drawn from the seed.
	std::mt19937_64 rng(seed ^ 0x5eed5eedULL);
	const auto& d = random_drive;
	std::uniform_real_distribution<double> mean(d.min_rpm, d.max_rpm),
	    diff(-d.max_difference_rpm, d.max_difference_rpm);
	commands.clear();
	commands.push_back({0.0, 0.0, 0.0});
	double t = 0;
	if (d.standstill > 0) commands.push_back({t = d.standstill, 0.0, 0.0});
	while (t < duration)
	{
		const double m = mean(rng), dd = diff(rng);
		const double l = std::clamp(m + dd / 2, d.min_rpm, d.max_rpm);
		const double r = std::clamp(m - dd / 2, d.min_rpm, d.max_rpm);
		commands.push_back({t + d.ramp, l * kRpm, r * kRpm});
		t += d.segment;
		commands.push_back({t, l * kRpm, r * kRpm});
	}
}

std::pair<double, double> Scenario::commandAt(double t) const
{
	if (commands.empty()) return {0, 0};
	if (t <= commands.front().t) return {commands.front().omega_l, commands.front().omega_r};
	for (std::size_t k = 1; k < commands.size(); ++k)
		if (t < commands[k].t)
		{
			const auto &a = commands[k - 1], &b = commands[k];
			const double f = (t - a.t) / (b.t - a.t);
			return {a.omega_l + f * (b.omega_l - a.omega_l),
			        a.omega_r + f * (b.omega_r - a.omega_r)};
		}
	return {commands.back().omega_l, commands.back().omega_r};
}

}  // namespace skidloc::sim
