// The simulator's second truth (the kinematic ICR model) and its mismatch knobs.

#include "../../common/test_robot.h"

#include <skidloc/sim/kinematic_icr.h>
#include <skidloc/sim/mismatch.h>
#include <skidloc/sim/terrain_map.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc;
using namespace skidloc::sim;

namespace
{
using Ground = std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>;

Ground on(const dynamics::TerrainMaterial& m)
{
	return {&m, &m, &m, &m};
}

/** Runs the model with constant wheel speeds until the twist has settled. */
dynamics::PlanarState settle(KinematicIcrModel& k, double wl, double wr, const Ground& g,
                             double seconds = 3)
{
	dynamics::PlanarState s;
	for (int i = 0; i < seconds * 1000; ++i) s = k.step(s, wl, wr, g, 1e-3);
	return s;
}
}  // namespace

TEST(KinematicIcr, TracksOnTheirWheelsAreADifferentialDrive)
{
	// ICRs at ±W/2 and none ahead of G: the no-slip differential drive.
	KinematicIcrParams p;
	p.defaults = {1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0};
	const auto robot = test::testRobot();
	KinematicIcrModel k(p, robot, 1);
	const dynamics::TerrainMaterial concrete;
	const double wl = 4.0, wr = 6.0, r = robot.wheel_radius, W = robot.track_width;
	const auto s = settle(k, wl, wr, on(concrete));
	EXPECT_NEAR(s.v_x, 0.5 * r * (wl + wr), 1e-6);
	EXPECT_NEAR(s.yaw_rate, r * (wr - wl) / W, 1e-6);
	EXPECT_NEAR(s.v_y, 0.0, 1e-9);
	const auto d = k.evaluate(s, wl, wr, on(concrete));
	for (const auto& w : d.wheels) EXPECT_NEAR(w.slip, 0.0, 1e-6);
}

TEST(KinematicIcr, TheRobotTurnsAboutItsIcrsAndSIsTheirOffset)
{
	// Martínez et al. 2005, eq. (3) of the paper: v_y = −x_v ψ̇, and each side's contact
	// points are at rest at y_l, y_r.
	KinematicIcrParams p;
	p.defaults = {1.4, 1.2, 0.05, 0.0, 0.0, 0.0, 5.0, 0.0};
	const auto robot = test::testRobot();
	KinematicIcrModel k(p, robot, 1);
	const dynamics::TerrainMaterial concrete;
	const double wl = 7.0, wr = 3.0, r = robot.wheel_radius, W = robot.track_width;
	const auto s = settle(k, wl, wr, on(concrete));
	const double y_l = 1.4 * W / 2, y_r = -1.2 * W / 2;
	EXPECT_NEAR(s.v_x - s.yaw_rate * y_l, r * wl, 1e-6);  // left contact points at rest
	EXPECT_NEAR(s.v_x - s.yaw_rate * y_r, r * wr, 1e-6);
	EXPECT_NEAR(-s.v_y / s.yaw_rate, 0.05, 1e-6);  // S = x_v
	// The ICRs further out than the wheels: the outer (left) side's rims run faster than its
	// wheel centres (driving slip), the inner side's slower (braking).
	const auto d = k.evaluate(s, wl, wr, on(concrete));
	EXPECT_GT(d.wheels[0].slip, 0.0);
	EXPECT_LT(d.wheels[2].slip, 0.0);
}

TEST(KinematicIcr, ADriftingMaterialSlidesTheRobotOnlyWhileItsWheelsRoll)
{
	KinematicIcrParams p;
	p.defaults = {1.3, 1.3, 0.04, 0.0, 0.0, 0.0, 5.0, 0.0};
	IcrMaterial ice = p.defaults;
	ice.drift_speed = 0.25;
	ice.drift_direction = -M_PI / 2;
	dynamics::TerrainMaterial ground;
	ground.name = "ice";
	p.materials["ice"] = ice;
	KinematicIcrModel k(p, test::testRobot(), 1);
	auto s = settle(k, 0.0, 0.0, on(ground));
	EXPECT_NEAR(std::hypot(s.v_x, s.v_y), 0.0, 1e-12);  // braked wheels hold it
	s = settle(k, 5.0, 5.0, on(ground));
	// Heading 0: the world's −y is the body's −y.
	EXPECT_NEAR(s.v_y, -0.25, 1e-6);
	const auto d = k.evaluate(s, 5.0, 5.0, on(ground));
	for (const auto& w : d.wheels) EXPECT_TRUE(w.sliding);
}

TEST(KinematicIcr, TheParametersVarySlowlyAndDeterministically)
{
	KinematicIcrParams p;
	p.defaults = {1.3, 1.3, 0.04, 0.0, 0.05, 0.01, 5.0, 0.0};
	const dynamics::TerrainMaterial concrete;
	KinematicIcrModel a(p, test::testRobot(), 7), b(p, test::testRobot(), 7),
	    c(p, test::testRobot(), 8);
	dynamics::PlanarState sa, sb, sc;
	std::vector<double> S;
	for (int i = 0; i < 20000; ++i)
	{
		sa = a.step(sa, 7.0, 3.0, on(concrete), 1e-3);
		sb = b.step(sb, 7.0, 3.0, on(concrete), 1e-3);
		sc = c.step(sc, 7.0, 3.0, on(concrete), 1e-3);
		if (i % 1000 == 999) S.push_back(-sa.v_y / sa.yaw_rate);
	}
	EXPECT_EQ(sa.x, sb.x);  // the same seed, the same motion
	EXPECT_NE(sa.x, sc.x);
	// S moves by about its σ (1 cm) over 20 s, by √(2·1 s/5 s) of it from one second to the
	// next (6 mm).
	double step = 0;
	for (std::size_t i = 1; i < S.size(); ++i) step = std::max(step, std::abs(S[i] - S[i - 1]));
	EXPECT_LT(step, 0.015);
	EXPECT_GT(*std::max_element(S.begin(), S.end()) - *std::min_element(S.begin(), S.end()), 0.002);
}

TEST(Mismatch, TheTrueRobotAndTheImuAxes)
{
	io::YamlSection y(mrpt::containers::yaml::FromText(
	                      "{wheel_radius_scale: 1.08, track_width_scale: 0.9, "
	                      "imu_misalignment_deg: [0, 0, 20], imu_offset: [0.05, 0, 0]}"),
	                  "s.yaml", "mismatch");
	const Mismatch m = Mismatch::load(y);
	const auto nominal = test::testRobot();
	const auto real = m.trueRobot(nominal);
	EXPECT_NEAR(real.wheel_radius, 1.08 * nominal.wheel_radius, 1e-15);
	EXPECT_NEAR(real.track_width, 0.9 * nominal.track_width, 1e-15);
	EXPECT_NEAR(real.imu_position.x(), nominal.imu_position.x() + 0.05, 1e-15);
	// An IMU turned 20° left reads the body's forward acceleration partly on its −y axis.
	Eigen::Vector3d a(1.0, 0.0, 9.81), w(0.0, 0.0, 0.3);
	m.toImuFrame(a, w);
	const double c = std::cos(20 * M_PI / 180), sn = std::sin(20 * M_PI / 180);
	EXPECT_NEAR(a.x(), c, 1e-12);
	EXPECT_NEAR(a.y(), -sn, 1e-12);
	EXPECT_NEAR(a.z(), 9.81, 1e-12);
	EXPECT_NEAR(w.z(), 0.3, 1e-12);
}

TEST(Mismatch, DropoutsLoseTheirShareInBursts)
{
	io::YamlSection y(
	    mrpt::containers::yaml::FromText("{encoder_dropout: 0.1, encoder_dropout_burst: 4}"),
	    "s.yaml", "mismatch");
	EncoderDropouts d(Mismatch::load(y), 3);
	int lost = 0, bursts = 0;
	bool prev = false;
	const int n = 200000;
	for (int i = 0; i < n; ++i)
	{
		const bool l = d.drop();
		lost += l;
		bursts += l && !prev;
		prev = l;
	}
	EXPECT_NEAR(lost / double(n), 0.1, 0.005);
	EXPECT_NEAR(lost / double(bursts), 4.0, 0.2);  // back-to-back bursts merge a little
}

TEST(Mismatch, BadValuesNameTheKey)
{
	for (const char* bad : {"{wheel_radius_scale: 3}", "{imu_misalignment_deg: [0, 45, 0]}",
	                        "{encoder_dropout: 1.5}", "{imu_offset: [0, 0]}", "{speed: 2}"})
	{
		io::YamlSection y(mrpt::containers::yaml::FromText(bad), "s.yaml", "mismatch");
		EXPECT_THROW(Mismatch::load(y), io::ConfigError) << bad;
	}
}
