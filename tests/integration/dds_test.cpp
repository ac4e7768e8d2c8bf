// skidloc over DDS end to end, process to process (ctest runs this inside a network namespace
// with only the loopback interface; the processes use config/dds/loopback.xml): play → live
// equals replay, a late subscriber gets the current alert, a publisher that dies and comes
// back, clean shutdown on SIGINT, bad profiles.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kExe = quote(SKIDLOC_EXE);

std::vector<std::vector<double>> readTum(const fs::path& p)
{
	std::vector<std::vector<double>> rows;
	std::ifstream f(p);
	for (std::string l; std::getline(f, l);)
	{
		if (l.empty() || l[0] == '#') continue;
		std::istringstream s(l);
		std::vector<double> r(8);
		for (auto& v : r) s >> v;
		rows.push_back(r);
	}
	return rows;
}

double maxPositionDifference(const std::vector<std::vector<double>>& a,
                             const std::vector<std::vector<double>>& b)
{
	double d = 0;
	for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
		d = std::max(d, std::hypot(a[i][1] - b[i][1], a[i][2] - b[i][2], a[i][3] - b[i][3]));
	return d;
}

TEST(DdsEndToEnd, PlayIntoLiveGivesReplaysTrajectoryWithoutLoss)
{
	// One `play` at twice real time, two `live` subscribers: the default (no reordering, the
	// lowest latency) and one that reorders within 0.5 s of data time (replay reorders within
	// 50 ms of file order; over DDS the two topics also differ in delivery, by more under load).
	const auto dir = freshDir("dds_live_replay");
	// play carries point clouds (sensor_msgs/PointCloud2), not 2-D scans: the maps compared
	// are the 3-D LiDAR's (figure8 also holds the 2-D LiDAR for MRPT's apps).
	const std::string map_3d = "mapping: {sensor_labels: [lidar]}\n";
	std::ofstream(dir / "exact.yaml") << "robot: " << kSrc << "/config/robot.yaml\n"
	                                  << "estimator: {class_name: skidloc::SlipAwareEKF}\n"
	                                  << "live_reorder_window: 0.5\n"
	                                  << map_3d;
	std::ofstream(dir / "default.yaml") << "robot: " << kSrc << "/config/robot.yaml\n"
	                                    << "estimator: {class_name: skidloc::SlipAwareEKF}\n"
	                                    << map_3d;
	const std::string rawlog = quote(kSrc + "/rawlogs/figure8.rawlog");
	const auto live = [&](const std::string& name)
	{
		return kExe + " live --quiet --idle-exit 2 --config " +
		       quote((dir / (name + ".yaml")).string()) + " --out " + quote((dir / name).string()) +
		       " & ";
	};
	const auto r = run(live("default") + live("exact") + kExe +
	                   " play --rate 2 --subscribers 2 --rawlog " + rawlog + " && wait");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	ASSERT_EQ(run(kExe + " replay --quiet --config " + quote((dir / "default.yaml").string()) +
	              " --rawlog " + rawlog + " --out " + quote((dir / "replay").string()))
	              .exit_code,
	          0);
	const auto replay = readTum(dir / "replay" / "trajectory.tum");
	const auto rs = json::parse(slurp(dir / "replay" / "summary.json"));
	ASSERT_GT(replay.size(), 3000u);  // 31 s at 125 Hz
	for (const std::string name : {"default", "exact"})
	{
		const auto tum = readTum(dir / name / "trajectory.tum");
		const auto s = json::parse(slurp(dir / name / "summary.json"));
		ASSERT_EQ(tum.size(), replay.size()) << name;
		for (std::size_t i = 0; i < tum.size(); ++i) ASSERT_EQ(tum[i][0], replay[i][0]) << i;
		// No sample lost: every IMU and wheel sample of the rawlog went through the filter.
		EXPECT_EQ(s["dds"]["received"]["imu"], rs["samples"]["imu"]) << name;
		EXPECT_EQ(s["samples"], rs["samples"]) << name;
		EXPECT_EQ(s["skipped_total"], 0) << name;
		EXPECT_EQ(s["status"], "ok");
		const double d = maxPositionDifference(tum, replay);
		// The LiDAR too (sensor_msgs/PointCloud2, its mount on tf_static): the same map.
		EXPECT_EQ(s["dds"]["received"]["point_clouds"], rs["mapping"]["observations"]) << name;
		EXPECT_EQ(s["mapping"]["observations_inserted"], rs["mapping"]["observations_inserted"]);
		if (name == "exact")
		{
			EXPECT_LT(d, 1e-9);  // the same samples in the same order: the same numbers
			EXPECT_EQ(slurp(dir / name / "map.bt"), slurp(dir / "replay" / "map.bt"));
		}
		else
			EXPECT_LT(d, 0.05) << "wheel readings delivered after a later IMU sample: "
			                   << s.value("samples_out_of_order", 0);
	}
}

TEST(DdsEndToEnd, RunWithADdsSourceIsLive)
{
	// `live` is `run` with a skidloc::DdsSource: the same config's `source:` entry, fed by
	// `play`, gives replay's trajectory (reordering within 0.5 s of data time, as above).
	const auto dir = freshDir("dds_run_source");
	std::ofstream(dir / "c.yaml") << "robot: " << kSrc << "/config/robot.yaml\n"
	                              << "estimator: {class_name: skidloc::SlipAwareEKF}\n"
	                              << "live_reorder_window: 0.5\n"
	                              << "mapping: {sensor_labels: [lidar]}\n"
	                              << "source: {class_name: skidloc::DdsSource, params: "
	                                 "{idle_exit: 2, quiet: true}}\n";
	const std::string cfg = quote((dir / "c.yaml").string()),
	                  rawlog = quote(kSrc + "/rawlogs/figure8.rawlog");
	const auto r =
	    run(kExe + " run --quiet --config " + cfg + " --out " + quote((dir / "run").string()) +
	        " & " + kExe + " play --rate 2 --subscribers 1 --rawlog " + rawlog + " && wait");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	ASSERT_EQ(run(kExe + " replay --quiet --config " + cfg + " --rawlog " + rawlog + " --out " +
	              quote((dir / "replay").string()))
	              .exit_code,
	          0);
	const auto replay = readTum(dir / "replay" / "trajectory.tum");
	const auto tum = readTum(dir / "run" / "trajectory.tum");
	const auto s = json::parse(slurp(dir / "run" / "summary.json"));
	const auto rs = json::parse(slurp(dir / "replay" / "summary.json"));
	EXPECT_EQ(s["source"], "dds");
	EXPECT_EQ(s["status"], "ok");  // `run` in the background: its exit is not r's
	EXPECT_EQ(s["skipped_total"], 0);
	EXPECT_EQ(s["samples"], rs["samples"]);
	ASSERT_GT(replay.size(), 3000u);
	ASSERT_EQ(tum.size(), replay.size());
	EXPECT_LT(maxPositionDifference(tum, replay), 1e-9);
}

TEST(DdsEndToEnd, LateSubscriberGetsTheCurrentAlert)
{
	// circle_sand alerts while replaying; the subscriber starts only after the replay has
	// finished (its summary.json is written) and still gets the latest alert.
	const auto dir = freshDir("dds_late_alert");
	const auto out = dir / "replay";
	const auto r = run(
	    kExe + " replay --dds --linger 8 --no-map --quiet --robot-id rover1 --rawlog " +
	    quote(kSrc + "/rawlogs/circle_sand.rawlog") + " --out " + quote(out.string()) +
	    " & i=0; while [ ! -f " + quote((out / "summary.json").string()) +
	    " ] && [ $i -lt 1800 ]; do sleep 0.1; i=$((i+1)); done; " +  // at most 3 min: a crash fails
	    kExe + " echo --topic alerts --count 1 --timeout 6; e=$?; wait; exit $e");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto line = r.output.substr(r.output.find('{'));
	const auto a = json::parse(line.substr(0, line.find('\n')));
	EXPECT_EQ(a["robot_id"], "rover1");
	EXPECT_FALSE(a["active"].get<bool>());  // the run ended: its last alert has ended too
	const auto s = json::parse(slurp(out / "summary.json"));
	EXPECT_GT(s["alerts"].get<int>(), 0);
}

TEST(DdsEndToEnd, CalibrationIsPublishedWithTheState)
{
	// The online calibration's estimates reach a fleet operator: the latest one is kept for a
	// late subscriber (at most 1 Hz), and it is the run's final one of summary.json.
	const auto dir = freshDir("dds_calibration");
	const auto out = dir / "replay";
	const auto r = run(
	    kExe + " replay --dds --linger 8 --no-map --quiet --robot-id rover1 --rawlog " +
	    quote(kSrc + "/rawlogs/figure8.rawlog") + " --out " + quote(out.string()) +
	    " & i=0; while [ ! -f " + quote((out / "summary.json").string()) +
	    " ] && [ $i -lt 1800 ]; do sleep 0.1; i=$((i+1)); done; " +  // at most 3 min: a crash fails
	    kExe + " echo --topic calibration --count 1 --timeout 6; e=$?; wait; exit $e");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto line = r.output.substr(r.output.find('{'));
	const auto c = json::parse(line.substr(0, line.find('\n')));
	EXPECT_EQ(c["robot_id"], "rover1");
	const auto s = json::parse(slurp(out / "summary.json"));
	// The last message is at most 1 s before the end: the wheel scale moves slowly.
	EXPECT_NEAR(c["wheel_scale"].get<double>(), s["calibration"]["wheel_scale"].get<double>(),
	            0.005);
	EXPECT_LT(c["wheel_scale_std"].get<double>(), 0.05);
	EXPECT_GT(c["s0"].get<double>(), 0.0);
	// The effective track width too (1.06 W on this robot's simulated tyres, W = 0.40 m).
	EXPECT_NEAR(c["effective_track_width"].get<double>(),
	            s["calibration"]["effective_track_width"].get<double>(), 0.005);
	EXPECT_NEAR(c["effective_track_width"].get<double>(), 0.425, 0.02);
	EXPECT_LT(c["effective_track_width_std"].get<double>(), 0.05 * 0.425);
}

TEST(DdsEndToEnd, LiveSurvivesAPublisherThatDiesAndComesBack)
{
	const auto dir = freshDir("dds_restart");
	const std::string rawlog = quote(kSrc + "/rawlogs/figure8.rawlog");
	// The times stretch with the build's speed (SKIDLOC_TEST_TIME_SCALE: the TSan build), the
	// data rate shrinks by as much: the same data in the same phases.
	const std::string rate = std::to_string(4.0 / timeScale());
	const auto r =
	    run(kExe + " live --no-map --idle-exit " + scaledSeconds(8) + " --out " +
	        quote(dir.string()) + " 2> " + quote((dir / "live.err").string()) + " & " +
	        "timeout -s INT --preserve-status " + scaledSeconds(3) + " " + kExe + " play --rate " +
	        rate + " --rawlog " + rawlog + "; p1=$?; sleep " + scaledSeconds(3) + "; " + kExe +
	        " play --rate " + rate + " --from 20 --rawlog " + rawlog +
	        "; p2=$?; wait; l=$?; echo codes $p1 $p2 $l; [ $p1 = 0 ] && [ $p2 = 0 ] && [ $l = 0 ]");
	ASSERT_EQ(r.exit_code, 0) << r.output << slurp(dir / "live.err");
	const auto s = json::parse(slurp(dir / "summary.json"));
	EXPECT_GE(s["dds"]["publishers_lost"].get<int>(), 1) << s.dump(1);
	EXPECT_GE(s["dds"]["publishers_back"].get<int>(), 1);
	EXPECT_GE(s["estimator_events"].value("imu_gaps", 0), 1);  // reported, covariance inflated
	// Data from both runs of the publisher: the first ~12 s and the last ~11 s.
	const auto tum = readTum(dir / "trajectory.tum");
	ASSERT_GT(tum.size(), 1000u);
	EXPECT_GT(tum.back()[0] - tum.front()[0], 25.0);
	EXPECT_NE(slurp(dir / "live.err").find("sensor publisher lost"), std::string::npos);
}

TEST(DdsEndToEnd, SigintStopsLiveCleanly)
{
	const auto dir = freshDir("dds_sigint");
	const auto r = run(kExe + " live --quiet --out " + quote(dir.string()) +
	                   " & pid=$!; sleep 2; kill -INT $pid; wait $pid");
	EXPECT_EQ(r.exit_code, 0) << r.output;
	const auto s = json::parse(slurp(dir / "summary.json"));
	EXPECT_EQ(s["status"], "interrupted");
	for (const char* f : {"trajectory.tum", "states.csv", "alerts.jsonl", "estimates.rawlog"})
		EXPECT_TRUE(fs::exists(dir / f)) << f;
	for (const auto& e : fs::directory_iterator(dir))
		EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(DdsEndToEnd, BadProfileIsOneClearLine)
{
	const auto r = run(kExe + " echo --topic odom --timeout 1 --dds-profile /nonexistent/p.xml");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_NE(r.err.find("/nonexistent/p.xml"), std::string::npos) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}
}  // namespace

namespace
{
TEST(DdsEndToEnd, DiscoveryServerProfileForFleets)
{
	// config/dds/discovery_server.xml with Fast DDS's own server on 127.0.0.1:11811.
	if (run("command -v fast-discovery-server").exit_code != 0) GTEST_SKIP() << "no fastdds-tools";
	const auto dir = freshDir("dds_discovery_server");
	const std::string profile = quote(kSrc + "/config/dds/discovery_server.xml");
	const auto r =
	    run("fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 > /dev/null 2>&1 & s=$!; "
	        "sleep 1; " +
	        kExe + " echo --topic odom --count 2 --timeout 20 --dds-profile " + profile + " > " +
	        quote((dir / "echo.jsonl").string()) + " & e=$!; sleep 0.5; " + kExe +
	        " replay --dds --rate 4 --no-map --quiet --dds-profile " + profile + " --rawlog " +
	        quote(kSrc + "/rawlogs/straight.rawlog") + " --out " + quote((dir / "out").string()) +
	        "; wait $e; c=$?; kill $s; exit $c");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto lines = slurp(dir / "echo.jsonl");
	EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 2) << lines;
	EXPECT_NE(lines.find("\"child_frame_id\":\"base_link\""), std::string::npos);
}
}  // namespace
