// CSV recordings: columns, units and frames as configured, every value carried to what replay
// sees, and bad files rejected with one line naming the file, line and column.

#include "../../common/test_robot.h"
#include "../../common/test_utils.h"
#include "replay_view.h"

#include <skidloc/io/errors.h>
#include <skidloc/recordings/csv_recording.h>
#include <skidloc/recordings/rawlog_export.h>
#include <skidloc/recordings/recording_checks.h>
#include <skidloc/recordings/sample_hold.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace skidloc;
using namespace skidloc::recordings;

namespace
{
const std::filesystem::path& dir()
{
	static const auto d = test::freshDir("recordings_csv");
	return d;
}

std::string write(const std::string& name, const std::string& text)
{
	const auto p = (dir() / name).string();
	std::ofstream(p) << text;
	return p;
}

/** An IMU at rest for 1 s then turning, 100 Hz; wheels at 10 Hz. */
struct Files
{
	std::string imu, wheels;
};
Files restThenTurn(const std::string& tag, double gyro_scale = 1, double accel_scale = 1,
                   bool frd = false, const std::string& header_imu = "t,gx,gy,gz,ax,ay,az")
{
	std::string imu = header_imu + "\n", wh = "t,w_left,w_right\n";
	char b[200];
	for (int i = 0; i < 300; ++i)
	{
		const double t = 1700000000.0 + 0.01 * i, wz = i < 100 ? 0.001 * std::sin(i) : 0.5;
		const double s = frd ? -1 : 1;
		std::snprintf(b, sizeof b, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t,
		              0.002 * std::cos(i) / gyro_scale, s * 0.001 / gyro_scale, s * wz / gyro_scale,
		              0.05 / accel_scale, s * 0.02 / accel_scale,
		              s * (9.81 + 0.01 * std::sin(3 * i)) / accel_scale);
		imu += b;
		if (i % 10 == 0)
		{
			std::snprintf(b, sizeof b, "%.3f,%.4f,%.4f\n", t, i < 100 ? 0.0 : 1.0 + 0.01 * i,
			              i < 100 ? 0.0 : 3.0 + 0.01 * i);
			wh += b;
		}
	}
	return {write(tag + "_imu.csv", imu), write(tag + "_wheels.csv", wh)};
}

std::string errorOf(const CsvFiles& f, const ImportOptions& o = {})
{
	try
	{
		auto r = readCsvRecording(f, o);
		dropRepeats(r, o);
		checkRecording(r);
	}
	catch (const io::InputError& e)
	{
		return e.what();
	}
	return "";
}
}  // namespace

TEST(CsvRecording, DefaultColumnsReachReplayValueForValue)
{
	const auto f = restThenTurn("default");
	ImportOptions o;
	auto r = readCsvRecording({f.imu, f.wheels, ""}, o);
	dropRepeats(r, o);
	const auto rep = checkRecording(r);
	EXPECT_NEAR(rep.imu.rate(), 100.0, 1e-3);  // times near 1.7e9 s carry 0.2 µs
	EXPECT_NEAR(rep.wheels.rate(), 10.0, 1e-4);
	EXPECT_NEAR(rep.rest_accel, 9.81, 0.02);
	const auto rawlog = (dir() / "default.rawlog").string();
	writeRawlog(r, {rawlog, "", {}, true});
	const auto v = test::replayView(rawlog, test::testRobot());
	ASSERT_EQ(v.imu.size(), 300u);
	ASSERT_EQ(v.wheels.size(), 29u);  // every wheel row but the first: an interval each
	for (int i = 0; i < 300; ++i)
	{
		const double t = 1700000000.0 + 0.01 * i, wz = i < 100 ? 0.001 * std::sin(i) : 0.5;
		EXPECT_NEAR(v.imu[i].t, t, 1e-6);
		EXPECT_NEAR(v.imu[i].gyro_body.x(), 0.002 * std::cos(i), 1e-6);
		EXPECT_NEAR(v.imu[i].gyro_body.y(), 0.001, 1e-9);
		EXPECT_NEAR(v.imu[i].gyro_body.z(), wz, 1e-6);
		EXPECT_NEAR(v.imu[i].accel_body.x(), 0.05, 1e-9);
		EXPECT_NEAR(v.imu[i].accel_body.y(), 0.02, 1e-9);
		EXPECT_NEAR(v.imu[i].accel_body.z(), 9.81 + 0.01 * std::sin(3 * i), 1e-6);
	}
	for (int k = 0; k < 29; ++k)
	{
		const int i = 10 * (k + 1);
		EXPECT_NEAR(v.wheels[k].t, 1700000000.0 + 0.01 * i, 1e-6);
		EXPECT_NEAR(v.wheels[k].dt, 0.1, 1e-6);
		EXPECT_NEAR(v.wheels[k].omega_l, i < 100 ? 0.0 : 1.0 + 0.01 * i, 1e-9);  // as recorded
		EXPECT_NEAR(v.wheels[k].omega_r, i < 100 ? 0.0 : 3.0 + 0.01 * i, 1e-9);
	}
}

TEST(CsvRecording, UnitsAndFramesAreConvertedToFluRadiansAndMetres)
{
	// deg/s, g and an FRD IMU; times in ns; wheel rim speeds in m/s with signs flipped.
	const double d2r = M_PI / 180;
	auto f = restThenTurn("units", d2r, 9.80665, true, "stamp,wx,wy,wz,fx,fy,fz");
	std::string wh = "stamp,l,r\n";
	for (int k = 0; k < 30; ++k)
		wh += std::to_string(1700000000000000000LL + 100000000LL * k) + "," +
		      std::to_string(k < 10 ? 0.0 : -0.2) + "," + std::to_string(k < 10 ? 0.0 : 0.4) + "\n";
	// the IMU file's time column in ns too
	std::ifstream in(f.imu);
	std::string line, imu;
	std::getline(in, line);
	imu = line + "\n";
	for (int i = 0; std::getline(in, line); ++i)
		imu += std::to_string(1700000000000000000LL + 10000000LL * i) +
		       line.substr(line.find(',')) + "\n";
	ImportOptions o;
	o.imu_columns = {"stamp", "wx", "wy", "wz", "fx", "fy", "fz"};
	o.wheel_columns = {"stamp", "l", "r"};
	o.time_scale = 1e-9;
	o.gyro_scale = d2r;
	o.accel_scale = 9.80665;
	o.imu_frame = Frame::frd;
	o.wheel_unit = WheelUnit::rim_m_per_s;
	o.wheel_radius = 0.2;
	o.left_sign = -1;
	auto r =
	    readCsvRecording({write("units_ns_imu.csv", imu), write("units_wheels.csv", wh), ""}, o);
	checkRecording(r);
	ASSERT_EQ(r.imu.size(), 300u);
	EXPECT_NEAR(r.imu[150].t, 1700000001.5, 1e-6);
	EXPECT_NEAR(r.imu[150].gyro.z(), 0.5, 1e-6);
	EXPECT_NEAR(r.imu[150].gyro.y(), 0.001, 1e-7);  // the file's 6 decimals of deg/s
	EXPECT_NEAR(r.imu[150].accel.z(), 9.81 + 0.01 * std::sin(450), 1e-5);
	EXPECT_NEAR(r.imu[150].accel.y(), 0.02, 1e-5);  // 6 decimals of g
	ASSERT_EQ(r.wheels.size(), 30u);
	EXPECT_NEAR(r.wheels[20].left, 1.0, 1e-9);  // −(−0.2 m/s) / 0.2 m
	EXPECT_NEAR(r.wheels[20].right, 2.0, 1e-9);
}

TEST(CsvRecording, TicksAndAnglesBecomeMeanSpeedsOverEachInterval)
{
	std::string wh = "t,w_left,w_right\n";
	for (int k = 0; k < 20; ++k)
		wh += std::to_string(1700000000.0 + 0.1 * k) + "," + std::to_string(100 * k) + "," +
		      std::to_string(250 * k) + "\n";
	const auto imu = restThenTurn("ticks").imu;
	ImportOptions o;
	o.wheel_unit = WheelUnit::ticks;
	o.ticks_per_rev = 1000;
	auto r = readCsvRecording({imu, write("ticks_wheels.csv", wh), ""}, o);
	const auto rawlog = (dir() / "ticks.rawlog").string();
	writeRawlog(r, {rawlog, "", {}, false});
	auto robot = test::testRobot();
	robot.encoder_ticks_per_rev = 1000;
	const auto v = test::replayView(rawlog, robot);
	ASSERT_EQ(v.wheels.size(), 19u);
	// MRPT's clock has 100 ns steps: an interval of 0.1 s is known to 1e-6 of itself
	for (const auto& w : v.wheels)
	{
		EXPECT_NEAR(w.omega_l, 100 * 2 * M_PI / 1000 / 0.1, 1e-5 * w.omega_l);
		EXPECT_NEAR(w.omega_r, 250 * 2 * M_PI / 1000 / 0.1, 1e-5 * w.omega_r);
	}
}

TEST(CsvRecording, BadFilesAreOneLineNamingFileLineAndColumn)
{
	const auto f = restThenTurn("bad");
	// a misnamed column: the error names it and lists the header
	ImportOptions o;
	o.imu_columns[3] = "gyro_z";
	auto e = errorOf({f.imu, f.wheels, ""}, o);
	EXPECT_NE(e.find(f.imu), std::string::npos) << e;
	EXPECT_NE(e.find("no column 'gyro_z'"), std::string::npos) << e;
	EXPECT_NE(e.find("t, gx, gy, gz, ax, ay, az"), std::string::npos) << e;
	// a cell that is not a number
	auto bad = write("bad_cell.csv", "t,w_left,w_right\n1700000000.0,0,0\n1700000000.1,abc,0\n");
	e = errorOf({f.imu, bad, ""});
	EXPECT_NE(e.find("bad_cell.csv: line 3, column 'w_left': not a number: 'abc'"),
	          std::string::npos)
	    << e;
	// time going backwards
	bad = write("back.csv", "t,w_left,w_right\n1700000000.5,0,0\n1700000000.2,0,0\n");
	e = errorOf({f.imu, bad, ""});
	EXPECT_NE(e.find("back.csv: line 3, column 't': time goes back"), std::string::npos) << e;
	EXPECT_NE(e.find("on line 2"), std::string::npos) << e;
	// an accelerometer in g read as m/s²
	const auto g = restThenTurn("in_g", 1, 9.80665);
	e = errorOf({g.imu, g.wheels, ""});
	EXPECT_NE(e.find("far from g"), std::string::npos) << e;
	EXPECT_NE(e.find("--accel-unit g"), std::string::npos) << e;
	// an FRD IMU read as FLU
	const auto frd = restThenTurn("frd", 1, 1, true);
	e = errorOf({frd.imu, frd.wheels, ""});
	EXPECT_NE(e.find("z points down"), std::string::npos) << e;
	// deg/s read as rad/s: 0.5 rad/s is 28.6 deg/s, beyond no robot; 2000 deg/s is
	const auto deg = restThenTurn("deg", 0.01);
	e = errorOf({deg.imu, deg.wheels, ""});
	EXPECT_NE(e.find("--gyro-unit deg/s"), std::string::npos) << e;
	// a reference on another time base
	const auto gt = write("relative.tum", "0.0 0 0 0 0 0 0 1\n1.0 1 0 0 0 0 0 1\n");
	e = errorOf({f.imu, f.wheels, gt});
	EXPECT_NE(e.find("do not overlap the IMU's"), std::string::npos) << e;
	// the fixture itself passes
	EXPECT_EQ(errorOf({f.imu, f.wheels, ""}), "");
}

TEST(CsvRecording, NonFiniteRowsAndRepeatedTimesAreDroppedAndCounted)
{
	const auto f = restThenTurn("nan");
	const auto wh =
	    write("nan_wheels.csv",
	          "t,w_left,w_right\n1700000000.0,0,0\n1700000000.1,nan,0\n"
	          "1700000000.1,0,0\n1700000000.2,0,0\n1700000000.2,0,0\n1700000000.3,0,0\n");
	const auto r = readCsvRecording({f.imu, wh, ""}, {});
	EXPECT_EQ(r.wheels.size(), 4u);
	EXPECT_EQ(r.wheel_stats.read, 6u);
	EXPECT_EQ(r.wheel_stats.dropped.at("non_finite"), 1u);
	EXPECT_EQ(r.wheel_stats.dropped.at("same_time"), 1u);
}
