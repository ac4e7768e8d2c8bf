// Scenario files: the shipped ones load; bad ones are errors naming the file and key.

#include <skidloc/io/errors.h>
#include <skidloc/sim/scenario.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

using namespace skidloc;

namespace
{
io::RobotConfig robot()
{
	return io::RobotConfig::load(std::string(SKIDLOC_SOURCE_DIR) + "/config/robot.yaml");
}

const char* kBase = R"(name: t
duration: 5.0
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 1.0, left_rpm: 60, right_rpm: 30}
)";

std::string errorOf(const std::string& text, std::string* path = nullptr)
{
	static int n = 0;
	const auto f =
	    std::filesystem::temp_directory_path() /
	    ("skidloc_scn_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml");
	std::ofstream(f) << text;
	if (path) *path = f.string();
	try
	{
		sim::Scenario::load(f.string(), robot());
		return "";
	}
	catch (const io::ConfigError& e)
	{
		return e.what();
	}
}
}  // namespace

TEST(Scenario, ShippedScenariosLoad)
{
	for (const char* n : {"figure8", "circle_sand", "straight", "spiral", "random_mixed",
	                      "calibration", "figure8_gyro_bias"})
	{
		auto sc = sim::Scenario::load(sim::Scenario::resolve(n), robot());
		sc.prepare(1);
		EXPECT_EQ(sc.name, n);
		EXPECT_GT(sc.duration, 0);
		EXPECT_FALSE(sc.commands.empty());
	}
}

TEST(Scenario, CommandsInterpolateLinearly)
{
	auto sc = sim::Scenario::load(sim::Scenario::resolve("figure8"), robot());
	constexpr double rpm = 2 * M_PI / 60;
	auto [l, r] = sc.commandAt(12.5);  // halfway through the 10.5–14.5 s ramp
	EXPECT_NEAR(l, 60 * rpm, 1e-9);
	EXPECT_NEAR(r, 60 * rpm, 1e-9);
	std::tie(l, r) = sc.commandAt(100);  // held after the last keyframe
	EXPECT_NEAR(l, 0, 1e-12);
}

TEST(Scenario, RandomDriveDependsOnTheSeed)
{
	auto a = sim::Scenario::load(sim::Scenario::resolve("random_mixed"), robot());
	auto b = a, c = a;
	a.prepare(1);
	b.prepare(1);
	c.prepare(2);
	EXPECT_EQ(a.commandAt(7.0), b.commandAt(7.0));
	EXPECT_NE(a.commandAt(7.0), c.commandAt(7.0));
}

TEST(Scenario, GyroBiasSigmaPerAxisOrForAll)
{
	const auto load = [](const std::string& text)
	{
		const auto f = std::filesystem::temp_directory_path() /
		               ("skidloc_scn_gyro_" + std::to_string(::getpid()) + ".yaml");
		std::ofstream(f) << kBase << text;
		return sim::Scenario::load(f.string(), robot()).sensors.imu.gyro_bias_sigma;
	};
	EXPECT_EQ(load("sensors: {imu: {gyro_bias_sigma: [0, 0, 0.05]}}\n"),
	          Eigen::Vector3d(0, 0, 0.05));
	EXPECT_EQ(load("sensors: {imu: {gyro_bias_sigma: 0.01}}\n"), Eigen::Vector3d::Constant(0.01));
	EXPECT_EQ(load(""), Eigen::Vector3d::Constant(0.005));  // the default part
	auto e = errorOf(std::string(kBase) + "sensors: {imu: {gyro_bias_sigma: [0, -1, 0]}}\n");
	EXPECT_NE(e.find("sensors.imu.gyro_bias_sigma"), std::string::npos) << e;
	e = errorOf(std::string(kBase) + "sensors: {imu: {gyro_bias_sigma: [0, 1]}}\n");
	EXPECT_NE(e.find("expected 3 numbers"), std::string::npos) << e;
}

TEST(Scenario, BadInputNamesFileAndKey)
{
	std::string file;
	auto e = errorOf(std::string(kBase) + "speed: 3\n", &file);
	EXPECT_NE(e.find(file), std::string::npos) << e;
	EXPECT_NE(e.find("'speed'"), std::string::npos) << e;

	e = errorOf(
	    std::regex_replace(std::string(kBase), std::regex("duration: 5.0"), "duration: -2"));
	EXPECT_NE(e.find("'duration'"), std::string::npos) << e;
	EXPECT_NE(e.find("> 0"), std::string::npos) << e;

	e = errorOf(
	    std::regex_replace(std::string(kBase), std::regex("left_rpm: 60"), "left_rpm: 400"));
	EXPECT_NE(e.find("commands[1].left_rpm"), std::string::npos) << e;
	EXPECT_NE(e.find("max_wheel_speed"), std::string::npos) << e;

	e = errorOf(
	    std::string(kBase) +
	    "terrain:\n  regions:\n    - {material: sand, polygon: [[0,0],[1,0],[1,1],[0,1]]}\n");
	EXPECT_NE(e.find("terrain.regions[0].polygon"), std::string::npos) << e;
	EXPECT_NE(e.find("not closed"), std::string::npos) << e;

	e = errorOf(
	    std::string(kBase) +
	    "terrain:\n  regions:\n    - {material: sand, polygon: [[0,0],[1,0],[1,1],[0,1],[0,0]]}\n"
	    "    - {material: grass, polygon: [[0.5,0.5],[2,0.5],[2,2],[0.5,2],[0.5,0.5]]}\n");
	EXPECT_NE(e.find("terrain.regions[1].polygon"), std::string::npos) << e;
	EXPECT_NE(e.find("overlaps"), std::string::npos) << e;

	e = errorOf(std::string(kBase) + "terrain: {default: lava}\n");
	EXPECT_NE(e.find("terrain.default"), std::string::npos) << e;

	e = errorOf(std::regex_replace(std::string(kBase), std::regex("t: 1.0"), "t: 0.0"));
	EXPECT_NE(e.find("increase"), std::string::npos) << e;
}
