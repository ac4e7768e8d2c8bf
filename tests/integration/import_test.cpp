// `skidloc import` through the real executable: CSV files and ROS bags in, a rawlog that
// replay runs on out; bad input is one line on stderr, a non-zero exit and no output file;
// and, when ../shared/realdata is there, the real robots' recordings.

#include "../common/bag_writers.h"
#include "../common/test_utils.h"

#include <skidloc/io/tum_writer.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace skidloc;
using namespace skidloc::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kExe = quote(SKIDLOC_EXE);
const fs::path kRealData = fs::path(kSrc) / ".." / "shared" / "realdata";

/** A smooth step from 0 to 1 over [a, a + 1] s and its rate [1/s]. */
std::pair<double, double> ramp(double t, double a)
{
	const double x = std::clamp(t - a, 0.0, 1.0);
	return {x * x * (3 - 2 * x), 6 * x * (1 - x)};
}

/** A 20 s drive: rest, straight at 0.5 m/s, a left turn, rest; IMU 100 Hz (a consistent
 *  specific force and rate), wheels 20 Hz (no slip), a reference at 10 Hz. */
fs::path writeDrive(const fs::path& dir)
{
	fs::create_directories(dir);
	std::ofstream imu(dir / "imu.csv"), wh(dir / "wheels.csv"), gt(dir / "gt.tum");
	imu << "t,gx,gy,gz,ax,ay,az\n";
	wh << "t,w_left,w_right\n";
	const double r = 0.1075, W = 0.4, t0 = 1700000000.0;
	for (auto* f : {&imu, &wh, &gt}) *f << std::fixed << std::setprecision(6);
	double x = 0, y = 0, yaw = 0;
	const int steps = 20000;  // integrated at 1 kHz
	for (int i = 0; i <= steps; ++i)
	{
		const double t = 0.001 * i;
		const auto [up, dup] = ramp(t, 2);
		const auto [down, ddown] = ramp(t, 17);
		const auto [in, din] = ramp(t, 8);
		const auto [out, dout] = ramp(t, 11);
		const double v = 0.5 * (up - down), a = 0.5 * (dup - ddown), w = 0.4 * (in - out);
		if (i % 10 == 0)
			imu << t0 + t << "," << 1e-4 * std::sin(i) << "," << -1e-4 << ","
			    << w + 2e-4 * std::cos(i) << "," << a << "," << v * w << ","
			    << 9.81 + 1e-3 * std::sin(7 * i) << "\n";
		if (i % 50 == 0)
			wh << t0 + t << "," << (v - 0.5 * W * w) / r << "," << (v + 0.5 * W * w) / r << "\n";
		if (i % 100 == 0)
			gt << t0 + t << " " << x << " " << y << " 0 0 0 " << std::sin(yaw / 2) << " "
			   << std::cos(yaw / 2) << "\n";
		x += 0.001 * v * std::cos(yaw), y += 0.001 * v * std::sin(yaw), yaw += 0.001 * w;
	}
	return dir;
}
}  // namespace

TEST(Import, CsvRunFolderBecomesARawlogThatReplayRuns)
{
	const auto dir = freshDir("import_csv");
	const auto run_dir = writeDrive(dir / "drive");
	const auto out = (dir / "drive.rawlog").string();
	auto r = run(kExe + " import --dir " + quote(run_dir.string()) + " --out " + quote(out) +
	             " --json --quiet");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto rep = json::parse(r.output.substr(0, r.output.rfind('}') + 1));
	EXPECT_EQ(rep["imu"]["written"], 2001);
	EXPECT_EQ(rep["wheels"]["written"], 401);
	EXPECT_NEAR(rep["wheels"]["rate_hz"].get<double>(), 20.0, 1e-3);
	EXPECT_EQ(rep["reference"]["written"], 201);
	EXPECT_FALSE(rep["imu"]["sample_and_hold"].get<bool>());
	ASSERT_TRUE(fs::exists(dir / "drive.gt.tum"));
	EXPECT_EQ(io::readTum((dir / "drive.gt.tum").string()).size(), 201u);

	const auto replay = dir / "replay";
	r = run(kExe + " replay --rawlog " + quote(out) + " --out " + quote(replay.string()) +
	        " --no-map --quiet");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto sum = json::parse(slurp(replay / "summary.json"));
	EXPECT_EQ(sum["samples"]["imu"], 2001);
	EXPECT_EQ(sum["samples"]["wheel_speeds"], 400);
	// the drive is simple enough for the default filter to follow within a few centimetres
	EXPECT_LT(ateRmse(SKIDLOC_EXE, (dir / "drive.gt.tum").string(), replay / "trajectory.tum"),
	          0.25);
}

TEST(Import, BagsOfBothRosVersionsThroughTheCommand)
{
	const auto dir = freshDir("import_bags");
	BagContents c;
	for (int i = 0; i < 300; ++i)
		c.imu.push_back({1700000000.0 + 0.01 * i, {0, 0, 0.001 * std::sin(i)}, {0, 0, 9.8}});
	for (int k = 0; k < 30; ++k)
		c.joints.push_back({1700000000.0 + 0.1 * k, {"left_wheel", "right_wheel"}, {}, {0.0, 0.0}});
	writeRos1Bag((dir / "run.bag").string(), c);
	writeRos2Bag((dir / "run_ros2").string(), c);
	for (const auto& bag : {dir / "run.bag", dir / "run_ros2"})
	{
		const auto out = (dir / (bag.stem().string() + ".rawlog")).string();
		const auto r = run(kExe + " import --bag " + quote(bag.string()) + " --out " + quote(out) +
		                   " --json --quiet");
		ASSERT_EQ(r.exit_code, 0) << r.output;
		const auto rep = json::parse(r.output);
		EXPECT_EQ(rep["imu"]["written"], 300) << bag;
		EXPECT_EQ(rep["wheels"]["written"], 30) << bag;
		EXPECT_TRUE(fs::exists(out));
	}
}

TEST(Import, BadInputIsOneLineNonZeroAndNothingWritten)
{
	const auto dir = freshDir("import_bad");
	const auto run_dir = writeDrive(dir / "drive");
	{
		std::ofstream bad(run_dir / "bad_wheels.csv");
		bad << "t,w_left,w_right\n1700000000.0,0,0\n1700000000.1,0,x\n";
		std::ofstream back(run_dir / "back_wheels.csv");
		back << "t,w_left,w_right\n1700000000.5,0,0\n1700000000.2,0,0\n";
	}
	BagContents bag;
	for (int i = 0; i < 100; ++i)
		bag.imu.push_back({1700000000.0 + 0.01 * i, {0, 0, 0}, {0, 0, 9.8}});
	for (int k = 0; k < 10; ++k)
		bag.joints.push_back(
		    {1700000000.0 + 0.1 * k, {"left_wheel", "right_wheel"}, {}, {0.0, 0.0}});
	writeRos1Bag((dir / "run.bag").string(), bag);
	writeRos2Bag((dir / "run_ros2").string(), bag);
	fs::create_directories(dir / "zstd");
	std::ofstream(dir / "zstd" / "metadata.yaml")
	    << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
	    << "  compression_format: zstd\n  relative_file_paths:\n    - zstd_0.db3.zstd\n";
	struct Case
	{
		std::string args, says;
	};
	const std::vector<Case> cases = {
	    {"--imu " + quote((run_dir / "imu.csv").string()) + " --wheels " +
	         quote((run_dir / "bad_wheels.csv").string()),
	     "bad_wheels.csv: line 3, column 'w_right': not a number: 'x'"},
	    {"--dir " + quote(run_dir.string()) + " --wheel-columns t,left,right", "no column 'left'"},
	    {"--dir " + quote(run_dir.string()) + " --accel-unit g", "far from g"},
	    {"--bag " + quote((run_dir / "imu.csv").string()), "not a rosbag2 sqlite3 file"},
	    {"--bag " + quote((dir / "none.bag").string()), "no such file"},
	    {"--imu " + quote((run_dir / "imu.csv").string()) + " --wheels " +
	         quote((run_dir / "back_wheels.csv").string()),
	     "back_wheels.csv: line 3, column 't': time goes back"},
	    {"--bag " + quote((dir / "run.bag").string()) + " --imu-topic /nope",
	     "no topic '/nope' (IMU); the bag has: /imu/data (sensor_msgs/Imu, 100)"},
	    {"--bag " + quote((dir / "zstd").string()), "compressed with 'zstd': decompress it first"},
	    {"--dir " + quote(run_dir.string()) + " --wheel-unit ticks --ticks-per-rev 500 --robot " +
	         quote(kSrc + "/config/robot.yaml"),
	     "encoder_ticks_per_rev 19150 differs from the recording's 500"},
	    {"--bag " + quote((dir / "run_ros2").string()) + " --right-joints rear_right",
	     "without the right wheel joints 'rear_right'; its joints: left_wheel, right_wheel"},
	    {"--dir " + quote(run_dir.string()) + " --wheel-unit ticks", "ticks_per_rev"},
	};
	for (const auto& c : cases)
	{
		const auto out = dir / "out.rawlog";
		const auto r = run(kExe + " import " + c.args + " --out " + quote(out.string()));
		EXPECT_NE(r.exit_code, 0) << c.args;
		EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_FALSE(fs::exists(out)) << c.args;
		EXPECT_FALSE(fs::exists(dir / "out.gt.tum")) << c.args;
	}
}

TEST(Import, RealRobotsRecordingsWhenTheDevelopmentSetIsThere)
{
	if (!fs::exists(kRealData / "README.md"))
		GTEST_SKIP() << "no real data at " << kRealData << " (a clone without ../shared/realdata)";
	const auto dir = freshDir("import_real");
	int runs = 0;
	for (const auto& robot : fs::directory_iterator(kRealData))
	{
		if (!robot.is_directory()) continue;
		for (const auto& e : fs::directory_iterator(robot))
		{
			if (!fs::exists(e.path() / "imu.csv")) continue;
			const auto meta = json::parse(slurp(e.path() / "robot.json"));
			const auto out = (dir / (e.path().filename().string() + ".rawlog")).string();
			const auto r = run(kExe + " import --dir " + quote(e.path().string()) + " --out " +
			                   quote(out) + " --json --quiet");
			ASSERT_EQ(r.exit_code, 0) << e.path() << ": " << r.output;
			const auto rep = json::parse(r.output);
			// every row the converter wrote is read, and nothing is lost that is not counted
			const auto counts = meta["counts"];
			EXPECT_EQ(rep["imu"]["read"], counts["imu"]) << e.path();
			EXPECT_EQ(rep["wheels"]["read"], counts["wheels"]) << e.path();
			std::size_t dropped = 0;
			for (const auto& [k, n] : rep["wheels"]["dropped"].items())
				dropped += n.get<std::size_t>();
			EXPECT_EQ(rep["wheels"]["written"].get<std::size_t>() + dropped,
			          counts["wheels"].get<std::size_t>())
			    << e.path();
			// the Husky's accelerometer reads 3 % high
			EXPECT_NEAR(rep["imu"]["rest_accel_norm"].get<double>(), 9.81, 0.5) << e.path();
			EXPECT_EQ(rep.contains("reference"), counts["gt"].get<int>() > 0) << e.path();
			++runs;
		}
	}
	EXPECT_GE(runs, 10);
}

TEST(Import, AFormatFileNamesColumnsUnitsAndFrames)
{
	const auto dir = freshDir("import_format");
	const auto run_dir = writeDrive(dir / "drive");
	// The same IMU as a logger in deg/s, g and FRD axes would write it, under other names.
	{
		std::ifstream in(run_dir / "imu.csv");
		std::ofstream out(dir / "frd.csv");
		out << std::fixed << std::setprecision(9);
		std::string line;
		std::getline(in, line);
		out << "stamp,wx,wy,wz,fx,fy,fz\n";
		while (std::getline(in, line))
		{
			std::stringstream ss(line);
			std::vector<double> v;
			for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
			const double r2d = 180 / M_PI, g = 9.80665;
			out << v[0] << "," << v[1] * r2d << "," << -v[2] * r2d << "," << -v[3] * r2d << ","
			    << v[4] / g << "," << -v[5] / g << "," << -v[6] / g << "\n";
		}
	}
	std::ofstream(dir / "format.yaml")
	    << "csv:\n  imu_columns: [stamp, wx, wy, wz, fx, fy, fz]\n"
	    << "imu:\n  gyro_unit: deg/s\n  accel_unit: g\n  frame: frd\n";
	const auto a = (dir / "a.rawlog").string(), b = (dir / "b.rawlog").string();
	ASSERT_EQ(run(kExe + " import --quiet --dir " + quote(run_dir.string()) + " --out " + quote(a))
	              .exit_code,
	          0);
	const auto r = run(kExe + " import --quiet --imu " + quote((dir / "frd.csv").string()) +
	                   " --wheels " + quote((run_dir / "wheels.csv").string()) + " --format " +
	                   quote((dir / "format.yaml").string()) + " --out " + quote(b));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	// what replay sees is the same drive, to the precision of the converted file
	const auto replay = [&](const std::string& rawlog, const std::string& name)
	{
		const auto out = dir / name;
		EXPECT_EQ(run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) + " --out " +
		              quote(out.string()))
		              .exit_code,
		          0);
		return json::parse(slurp(out / "summary.json"));
	};
	const auto sa = replay(a, "ra"), sb = replay(b, "rb");
	EXPECT_EQ(sa["samples"], sb["samples"]);
	EXPECT_LT(ateRmse(SKIDLOC_EXE, (dir / "a.gt.tum").string(), dir / "rb" / "trajectory.tum"),
	          0.25);
}

TEST(Import, DataBelowTheRatesTheFilterNeedsIsWarnedInTheSummary)
{
	const auto dir = freshDir("import_rates");
	const auto run_dir = writeDrive(dir / "drive");
	// keep every tenth wheel row: 2 Hz wheel data
	{
		std::ifstream in(run_dir / "wheels.csv");
		std::ofstream out(dir / "slow_wheels.csv");
		std::string line;
		for (int i = 0; std::getline(in, line); ++i)
			if (i == 0 || i % 10 == 1) out << line << "\n";
	}
	const auto rawlog = (dir / "slow.rawlog").string();
	ASSERT_EQ(
	    run(kExe + " import --quiet --imu " + quote((run_dir / "imu.csv").string()) + " --wheels " +
	        quote((dir / "slow_wheels.csv").string()) + " --out " + quote(rawlog))
	        .exit_code,
	    0);
	const auto out = dir / "replay";
	const auto r = run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) + " --out " +
	                   quote(out.string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto sum = json::parse(slurp(out / "summary.json"));
	ASSERT_TRUE(sum.contains("warnings")) << sum.dump(2);
	bool said = false;
	for (const auto& w : sum["warnings"])
		said |= w.get<std::string>().find("the wheel data runs at 2.0 Hz") != std::string::npos;
	EXPECT_TRUE(said) << sum["warnings"].dump();
	// and not about the 100 Hz IMU
	for (const auto& w : sum["warnings"])
		EXPECT_EQ(w.get<std::string>().find("the IMU runs at"), std::string::npos) << w;
}
