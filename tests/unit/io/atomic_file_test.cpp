// Output files appear complete or not at all.

#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace skidloc::io;

namespace
{
fs::path tempDir()
{
	auto d = fs::temp_directory_path() / ("skidloc_atomic_" + std::to_string(::getpid()));
	fs::create_directories(d);
	return d;
}
std::string slurp(const fs::path& p)
{
	std::ifstream f(p);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}
}  // namespace

TEST(AtomicFile, InvisibleUntilCommitThenComplete)
{
	const auto p = tempDir() / "a.txt";
	fs::remove(p);
	{
		AtomicFile f(p.string());
		f.stream() << "hello";
		EXPECT_FALSE(fs::exists(p));
		EXPECT_TRUE(fs::exists(f.tempPath()));
		f.commit();
	}
	EXPECT_EQ(slurp(p), "hello");
}

TEST(AtomicFile, AbandonedWriteKeepsPreviousContentAndLeavesNoTemp)
{
	const auto p = tempDir() / "b.txt";
	writeFileAtomically(p.string(), "old");
	std::string tmp;
	{
		AtomicFile f(p.string());
		tmp = f.tempPath();
		f.stream() << "new but never committed";
	}
	EXPECT_EQ(slurp(p), "old");
	EXPECT_FALSE(fs::exists(tmp));
}

TEST(AtomicFile, UnwritableFolderNamesThePath)
{
	try
	{
		AtomicFile f("/nonexistent_dir/x.txt");
		FAIL();
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/x.txt"), std::string::npos);
	}
}

TEST(Tum, RoundTrip)
{
	const auto p = tempDir() / "t.tum";
	{
		TumWriter w(p.string());
		StampedPose a;
		a.t = 1137834225.5;
		a.position = {1.5, -2.25, 0.0};
		a.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
		w.write(a);
		w.commit();
	}
	const auto v = readTum(p.string());
	ASSERT_EQ(v.size(), 1u);
	EXPECT_NEAR(v[0].t, 1137834225.5, 1e-6);
	EXPECT_NEAR(v[0].position.y(), -2.25, 1e-6);
	EXPECT_NEAR(v[0].orientation.angularDistance(
	                Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()))),
	            0, 1e-8);
}

TEST(Tum, MalformedLineNamesFileAndLine)
{
	const auto p = tempDir() / "bad.tum";
	std::ofstream(p) << "# header\n1 2 3 4 0 0 0 1\n1 2 x\n";
	try
	{
		readTum(p.string());
		FAIL();
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
	}
}
