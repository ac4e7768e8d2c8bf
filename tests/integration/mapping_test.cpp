// Mapping end to end through `skidloc replay`: the real MRPT datasets, the fast insertion
// against OctoMap's own on a whole run, maps from ground truth vs estimates, OctoMap's tools.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kDatasets = "/usr/share/mrpt/datasets/";

json replay(const std::string& rawlog, const fs::path& out, const std::string& extra = "")
{
	const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " + quote(rawlog) +
	                   " --out " + quote(out.string()) + " " + extra);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return json::parse(slurp(out / "summary.json"));
}

TEST(MappingDatasets, VelodyneVLP16SingleFrameAtStaticPose)
{
	const auto out = freshDir("map_vlp16");
	const auto s = replay(kDatasets + "test_velodyne_VLP16.rawlog", out, "--static-pose");
	const auto& m = s["mapping"];
	EXPECT_EQ(m["observations_inserted"], 1);
	EXPECT_GT(m["points_inserted"].get<int>(), 10000);  // raw packets decoded to points
	EXPECT_GT(m["voxels_occupied"].get<int>(), 3000);
	// A street scene around the sensor: tens of metres across, a few metres high.
	const auto lo = m["bbox_min"], hi = m["bbox_max"];
	EXPECT_GT(hi[0].get<double>() - lo[0].get<double>(), 20);
	EXPECT_LT(hi[2].get<double>() - lo[2].get<double>(), 20);
	EXPECT_TRUE(fs::exists(out / "map.bt"));
}

TEST(MappingDatasets, RgbdFrameUnprojectedWithItsSensorPose)
{
	const auto out = freshDir("map_rgbd");
	const auto s = replay(kDatasets + "tests_rgbd.rawlog", out, "--static-pose");
	const auto& m = s["mapping"];
	EXPECT_EQ(m["observations_inserted"], 1);
	EXPECT_GT(m["points_inserted"].get<int>(), 100000);
	// In front of the camera (x forward in the robot frame), within a few metres.
	EXPECT_GE(m["bbox_min"][0].get<double>(), -0.2);
	EXPECT_LT(m["bbox_max"][0].get<double>(), 6.0);
}

TEST(MappingDatasets, SenaTwoDLaserLoopWithOdometry)
{
	const auto out = freshDir("map_sena");
	const auto s =
	    replay(kDatasets + "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog", out);
	const auto& m = s["mapping"];
	EXPECT_GT(m["observations_inserted"].get<int>(), 200);
	// A building loop: tens of metres in x and y, the map a slice at the laser's height.
	EXPECT_GT(m["bbox_max"][0].get<double>() - m["bbox_min"][0].get<double>(), 30);
	EXPECT_LT(m["bbox_max"][2].get<double>() - m["bbox_min"][2].get<double>(), 0.3);
	const std::size_t skipped = m["observations_skipped_total"];
	EXPECT_EQ(m["observations_inserted"].get<std::size_t>() + skipped,
	          m["observations"].get<std::size_t>());
	// occupancy.csv: one row per inserted scan.
	std::ifstream csv(out / "occupancy.csv");
	std::size_t rows = 0;
	for (std::string l; std::getline(csv, l);) ++rows;
	EXPECT_EQ(rows, m["observations_inserted"].get<std::size_t>() + 1);
}

TEST(MappingReplay, FastInsertionWritesOctomapsOwnMap)
{
	// The whole figure-eight run mapped twice: the fast insertion and OctoMap's own
	// insertPointCloud give byte-identical map files.
	const auto dir = freshDir("map_equal");
	std::ofstream(dir / "plain.yaml")
	    << "robot: " << kSrc << "/config/robot.yaml\nestimator: skidloc::WheelOdometry\n"
	    << "mapping: {fast_insertion: false}\n";
	std::ofstream(dir / "fast.yaml")
	    << "robot: " << kSrc << "/config/robot.yaml\nestimator: skidloc::WheelOdometry\n"
	    << "mapping: {fast_insertion: true, threads: 2}\n";
	const std::string rawlog = kSrc + "/rawlogs/figure8.rawlog";
	const auto p =
	    replay(rawlog, dir / "plain", "--config " + quote((dir / "plain.yaml").string()));
	const auto f = replay(rawlog, dir / "fast", "--config " + quote((dir / "fast.yaml").string()));
	EXPECT_EQ(p["mapping"]["insertion"], "octomap");
	EXPECT_EQ(f["mapping"]["insertion"], "fast");
	EXPECT_GT(f["mapping"]["voxels_occupied"].get<int>(), 10000);
	EXPECT_EQ(slurp(dir / "plain" / "map.bt"), slurp(dir / "fast" / "map.bt"));
	EXPECT_EQ(slurp(dir / "plain" / "map.ot"), slurp(dir / "fast" / "map.ot"));
	EXPECT_EQ(slurp(dir / "plain" / "occupancy.csv"), slurp(dir / "fast" / "occupancy.csv"));
}

TEST(MappingReplay, GroundTruthPosesMapTheWorldBetterThanWheelOdometry)
{
	const auto dir = freshDir("map_quality");
	const std::string base = kSrc + "/rawlogs/figure8";
	replay(base + ".rawlog", dir / "gt", "--map-poses " + quote(base + ".gt.tum"));
	replay(base + ".rawlog", dir / "wheel", "--estimator skidloc::WheelOdometry");
	const auto r = run(quote(SKIDLOC_EXE) + " eval-map --json --world figure8 --map " +
	                   quote((dir / "gt" / "map.bt").string()) + " " +
	                   quote((dir / "wheel" / "map.ot").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto q = json::parse(r.output.substr(r.output.find('[')));
	ASSERT_EQ(q.size(), 2u);
	EXPECT_GT(q[0]["precision"].get<double>(), 0.97);  // true poses: the map is the world
	EXPECT_GT(q[0]["recall"].get<double>(), 0.9);
	EXPECT_LT(q[1]["precision"].get<double>(), q[0]["precision"].get<double>() - 0.1);
}

TEST(MappingReplay, OctomapToolsReadTheMaps)
{
	const auto out = freshDir("map_tools");
	replay(kSrc + "/rawlogs/straight.rawlog", out);
	for (const char* f : {"map.bt", "map.ot"})
	{
		const auto conv = out / (std::string(f) + ".ot");
		const auto r =
		    run("convert_octree " + quote((out / f).string()) + " " + quote(conv.string()));
		EXPECT_EQ(r.exit_code, 0) << r.output;
		EXPECT_GT(fs::file_size(conv), 1000u) << f;
	}
}

TEST(MappingReplay, NoMapAndBadMappingConfig)
{
	const auto out = freshDir("map_off");
	const auto s = replay(kSrc + "/rawlogs/straight.rawlog", out, "--no-map");
	EXPECT_FALSE(s.contains("mapping"));
	EXPECT_FALSE(fs::exists(out / "map.bt"));

	std::ofstream(out / "bad.yaml") << "robot: " << kSrc << "/config/robot.yaml\n"
	                                << "mapping: {resolution: 0}\n";
	const auto r =
	    run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " +
	        quote(kSrc + "/rawlogs/straight.rawlog") + " --out " + quote((out / "x").string()) +
	        " --config " + quote((out / "bad.yaml").string()));
	EXPECT_NE(r.exit_code, 0);
	EXPECT_NE(r.err.find("mapping.resolution"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
	// Checked when the config is loaded, by a command that does not map too.
	const auto c =
	    run(quote(SKIDLOC_EXE) + " calibrate --rawlog " + quote(kSrc + "/rawlogs/straight.rawlog") +
	        " --out " + quote((out / "robot.yaml").string()) + " --config " +
	        quote((out / "bad.yaml").string()));
	EXPECT_NE(c.exit_code, 0);
	EXPECT_NE(c.err.find("bad.yaml: key 'mapping.resolution'"), std::string::npos) << c.err;
	EXPECT_FALSE(fs::exists(out / "robot.yaml"));
}
}  // namespace

TEST(MappingReplay, NothingToMapWritesNoMapFilesAndSaysSo)
{
	// The calibration scenario has no LiDAR. OctoMap cannot read an empty tree back
	// (convert_octree rejects it), so no map.ot/map.bt is written, and an earlier run's maps
	// in the same folder do not stay beside this run's outputs.
	const auto dir = freshDir("map_empty");
	ASSERT_EQ(run(quote(SKIDLOC_EXE) + " sim --quiet --scenario calibration --seed 5 --out " +
	              quote((dir / "x.rawlog").string()))
	              .exit_code,
	          0);
	const auto out = dir / "out";
	fs::create_directories(out);
	std::ofstream(out / "map.bt") << "an earlier run's map";
	const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " +
	                   quote((dir / "x.rawlog").string()) + " --out " + quote(out.string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.err.find("nothing was mapped"), std::string::npos) << r.err;
	EXPECT_FALSE(fs::exists(out / "map.bt"));
	EXPECT_FALSE(fs::exists(out / "map.ot"));
	EXPECT_TRUE(fs::exists(out / "occupancy.csv"));
	const auto s = json::parse(slurp(out / "summary.json"));
	EXPECT_EQ(s["mapping"]["files"], json::array({"occupancy.csv"}));
	EXPECT_EQ(s["mapping"]["observations_inserted"], 0);
}
