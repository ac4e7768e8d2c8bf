// The run-time lookup of the data folder (io/data_dir.h): from the build tree the source tree's
// config/, as the compiled-in paths gave before; SKIDLOC_DATA_DIR first; clear errors.
// The installed layout is tested by tests/install/install_test.sh.

#include <skidloc/io/data_dir.h>
#include <skidloc/io/errors.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

namespace fs = std::filesystem;
using skidloc::io::ConfigError;
using skidloc::io::dataDir;
using skidloc::io::findDataFile;

namespace
{
/** Sets (or unsets) SKIDLOC_DATA_DIR for one test and restores it. */
class DataDirVariable
{
public:
	explicit DataDirVariable(const std::optional<std::string>& value)
	{
		if (const char* e = std::getenv(kName)) old_ = e;
		if (value)
			::setenv(kName, value->c_str(), 1);
		else
			::unsetenv(kName);
	}
	~DataDirVariable()
	{
		if (old_)
			::setenv(kName, old_->c_str(), 1);
		else
			::unsetenv(kName);
	}

private:
	static constexpr const char* kName = "SKIDLOC_DATA_DIR";
	std::optional<std::string> old_;
};

fs::path freshFolder(const std::string& name)
{
	const auto d =
	    fs::temp_directory_path() / ("skidloc_data_dir_" + std::to_string(::getpid()) + name);
	fs::remove_all(d);
	fs::create_directories(d);
	return d;
}

std::string errorOf(const std::string& relative)
{
	try
	{
		findDataFile(relative);
	}
	catch (const ConfigError& e)
	{
		return e.what();
	}
	return "";
}
}  // namespace

TEST(ConfigLookup, BuildTreeFindsTheSourceTree)
{
	DataDirVariable unset(std::nullopt);
	EXPECT_EQ(dataDir(), fs::path(SKIDLOC_SOURCE_DIR));
	// The same strings the compiled-in defaults were.
	EXPECT_EQ(findDataFile("config/skidloc.yaml"), SKIDLOC_SOURCE_DIR "/config/skidloc.yaml");
	EXPECT_EQ(findDataFile("config/dds/loopback.xml"),
	          SKIDLOC_SOURCE_DIR "/config/dds/loopback.xml");
	EXPECT_EQ(findDataFile("config/scenarios/figure8.yaml"),
	          SKIDLOC_SOURCE_DIR "/config/scenarios/figure8.yaml");
}

TEST(ConfigLookup, EnvironmentVariableComesFirst)
{
	const auto d = freshFolder("env");
	fs::create_directories(d / "config");
	std::ofstream(d / "config" / "skidloc.yaml") << "robot: robot.yaml\n";
	DataDirVariable set(d.string());
	EXPECT_EQ(dataDir(), d);
	EXPECT_EQ(findDataFile("config/skidloc.yaml"), (d / "config" / "skidloc.yaml").string());
	// Used alone: a file it lacks is not taken from the source tree.
	const auto err = errorOf("config/robot.yaml");
	EXPECT_NE(err.find((d / "config" / "robot.yaml").string()), std::string::npos) << err;
	EXPECT_NE(err.find("SKIDLOC_DATA_DIR"), std::string::npos) << err;
	EXPECT_EQ(err.find('\n'), std::string::npos) << err;
	fs::remove_all(d);
}

TEST(ConfigLookup, MissingFileNamesItAndTheVariable)
{
	DataDirVariable unset(std::nullopt);
	const auto err = errorOf("config/scenarios/no_such_scenario.yaml");
	EXPECT_NE(err.find(SKIDLOC_SOURCE_DIR "/config/scenarios/no_such_scenario.yaml"),
	          std::string::npos)
	    << err;
	EXPECT_NE(err.find("SKIDLOC_DATA_DIR"), std::string::npos) << err;
	EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(ConfigLookup, VariableWithoutConfigFolderIsAnError)
{
	const auto d = freshFolder("empty");
	DataDirVariable set(d.string());
	const auto err = errorOf("config/skidloc.yaml");
	EXPECT_NE(err.find("SKIDLOC_DATA_DIR=" + d.string()), std::string::npos) << err;
	EXPECT_NE(err.find("config/"), std::string::npos) << err;
	fs::remove_all(d);
}
