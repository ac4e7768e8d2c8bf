// Loading and validation of config/robot.yaml-style files.

#include <skidloc/io/errors.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/io/yaml_text.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

using skidloc::io::ConfigError;
using skidloc::io::RobotConfig;

namespace
{
const char* kValid = R"(
wheel_radius: 0.1075
track_width: 0.40
wheelbase: 0.27
mass: 12.0
yaw_inertia: 0.5
encoder_ticks_per_rev: 500
imu: {x: 0.05, y: -0.01, z: 0.2}
s_model: {a1: 0.02148, a2: 0.249, a3: 0.039}
)";

std::string writeTemp(const std::string& text)
{
	static int n = 0;
	const auto p =
	    std::filesystem::temp_directory_path() /
	    ("skidloc_cfg_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml");
	std::ofstream(p) << text;
	return p.string();
}

std::string replaceLine(const std::string& key, const std::string& line)
{
	return std::regex_replace(std::string(kValid), std::regex(key + ":[^\n]*"), line);
}

/** Loads and returns the error message ("" if it loaded). */
std::string loadError(const std::string& text, std::string* file = nullptr)
{
	const std::string f = writeTemp(text);
	if (file) *file = f;
	try
	{
		RobotConfig::load(f);
		return "";
	}
	catch (const ConfigError& e)
	{
		return e.what();
	}
}
}  // namespace

TEST(RobotConfig, LoadsValidFileAndShippedDefault)
{
	const auto c = RobotConfig::load(writeTemp(kValid));
	EXPECT_DOUBLE_EQ(c.wheel_radius, 0.1075);
	EXPECT_DOUBLE_EQ(c.track_width, 0.40);
	EXPECT_DOUBLE_EQ(c.imu_position.x(), 0.05);
	EXPECT_DOUBLE_EQ(c.imu_position.y(), -0.01);
	EXPECT_EQ(c.encoder_ticks_per_rev, 500);
	EXPECT_DOUBLE_EQ(c.s_model.a1, 0.02148);

	const auto shipped = RobotConfig::load(std::string(SKIDLOC_SOURCE_DIR) + "/config/robot.yaml");
	EXPECT_DOUBLE_EQ(shipped.s_model.a1, 0.02148);  // the paper's normalisation, 2.148 cm
	EXPECT_GT(shipped.mass_centre_x, 0.0);
}

TEST(RobotConfig, SModelDefaultsToThePapersCoefficients)
{
	const auto c = RobotConfig::load(writeTemp(replaceLine("s_model", "")));
	EXPECT_DOUBLE_EQ(c.s_model.a1, 0.02148);  // 2.148 cm
	EXPECT_DOUBLE_EQ(c.s_model.a2, 0.249);
	EXPECT_DOUBLE_EQ(c.s_model.a3, 0.039);
	EXPECT_DOUBLE_EQ(c.mass_centre_x, 0.0);
}

TEST(RobotConfig, UnknownKeyNamesFileAndKey)
{
	std::string file;
	const auto e = loadError(std::string(kValid) + "wheel_radus: 0.1\n", &file);
	EXPECT_NE(e.find(file), std::string::npos) << e;
	EXPECT_NE(e.find("'wheel_radus'"), std::string::npos) << e;
	EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
	EXPECT_NE(e.find("wheel_radius"), std::string::npos) << "lists the allowed keys: " << e;
}

TEST(RobotConfig, UnknownNestedKey)
{
	const auto e = loadError(replaceLine("imu", "imu: {x: 0, y: 0, z: 0, w: 1}"));
	EXPECT_NE(e.find("'imu.w'"), std::string::npos) << e;
}

TEST(RobotConfig, MissingRequiredKey)
{
	const auto e = loadError(replaceLine("track_width", ""));
	EXPECT_NE(e.find("'track_width'"), std::string::npos) << e;
	EXPECT_NE(e.find("missing"), std::string::npos) << e;
	const auto e2 = loadError(replaceLine("s_model", "s_model: {a1: 0.02, a2: 0.2}"));
	EXPECT_NE(e2.find("missing"), std::string::npos) << e2;
	EXPECT_NE(e2.find("'s_model.a3'"), std::string::npos) << e2;
}

TEST(RobotConfig, WrongType)
{
	auto e = loadError(replaceLine("mass", "mass: heavy"));
	EXPECT_NE(e.find("'mass'"), std::string::npos) << e;
	EXPECT_NE(e.find("number"), std::string::npos) << e;
	e = loadError(replaceLine("encoder_ticks_per_rev", "encoder_ticks_per_rev: 12.5"));
	EXPECT_NE(e.find("integer"), std::string::npos) << e;
	e = loadError(replaceLine("imu", "imu: 3"));
	EXPECT_NE(e.find("'imu'"), std::string::npos) << e;
	EXPECT_NE(e.find("map"), std::string::npos) << e;
	e = loadError(replaceLine("wheel_radius", "wheel_radius: [1, 2]"));
	EXPECT_NE(e.find("'wheel_radius'"), std::string::npos) << e;
}

TEST(RobotConfig, OutOfRangeValues)
{
	for (const auto& [key, line] : std::vector<std::pair<std::string, std::string>>{
	         {"wheel_radius", "wheel_radius: 0"},
	         {"wheel_radius", "wheel_radius: -0.1"},
	         {"track_width", "track_width: -1"},
	         {"wheelbase", "wheelbase: 0"},
	         {"mass", "mass: 0"},
	         {"yaw_inertia", "yaw_inertia: -2"},
	         {"encoder_ticks_per_rev", "encoder_ticks_per_rev: 0"}})
	{
		const auto e = loadError(replaceLine(key, line));
		EXPECT_NE(e.find("'" + key + "'"), std::string::npos) << e;
		EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
	}
	const auto e = loadError(replaceLine("wheel_radius", "wheel_radius: .nan"));
	EXPECT_NE(e.find("finite"), std::string::npos) << e;
}

TEST(RobotConfig, MissingOrMalformedFile)
{
	try
	{
		RobotConfig::load("/nonexistent/robot.yaml");
		FAIL();
	}
	catch (const ConfigError& e)
	{
		EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
	}
	std::string file;
	const auto e = loadError("wheel_radius: [1, 2\n", &file);
	EXPECT_NE(e.find(file), std::string::npos) << e;
	EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(YamlText, DirectivesAndBinaryAreErrorsNotHangs)
{
	// "%\xa7" made libfyaml loop forever (found by tests/fuzz/fuzz_config).
	for (const std::string& text : {std::string("%\xa7"), std::string("%YAML 1.2\n---\na: 1\n"),
	                                std::string("a: 1\nb: \x01\n"), std::string("a: \xff\xfe\n")})
	{
		try
		{
			skidloc::io::checkYamlText(text, "f.yaml");
			FAIL() << text;
		}
		catch (const skidloc::io::ConfigError& e)
		{
			EXPECT_EQ(std::string(e.what()).rfind("f.yaml:", 0), 0u) << e.what();
		}
	}
	EXPECT_NO_THROW(skidloc::io::checkYamlText("name: caf\xc3\xa9  # UTF-8\n", "f.yaml"));
}

TEST(YamlSection, ChoiceMapsNamesToValuesAndNamesTheChoicesWhenWrong)
{
	enum class Mode
	{
		a,
		b
	};
	const std::vector<std::pair<std::string, Mode>> names = {
	    {"first", Mode::a}, {"one", Mode::a}, {"second", Mode::b}};
	auto doc = mrpt::containers::yaml::FromText("{m: second, n: one, bad: third}");
	skidloc::io::YamlSection y(doc, "f.yaml", "sec");
	EXPECT_EQ(y.choice("m", Mode::a, names), Mode::b);
	EXPECT_EQ(y.choice("n", Mode::b, names), Mode::a);       // an alias
	EXPECT_EQ(y.choice("absent", Mode::b, names), Mode::b);  // the default
	try
	{
		y.choice("bad", Mode::a, names);
		ADD_FAILURE() << "no error";
	}
	catch (const ConfigError& e)
	{
		const std::string w = e.what();
		EXPECT_NE(w.find("f.yaml"), std::string::npos) << w;
		EXPECT_NE(w.find("sec.bad"), std::string::npos) << w;
		EXPECT_NE(w.find("must be first, one or second, got 'third'"), std::string::npos) << w;
	}
}
