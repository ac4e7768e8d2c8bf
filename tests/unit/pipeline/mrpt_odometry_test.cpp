// The files for MRPT's apps come out of one implementation fed two ways: from the run as it
// goes (MrptAppsStage, `replay --mrpt-odometry/--mrpt-simplemap`) and from a finished run's
// estimates.rawlog (writeMrptOdometry, writeMrptSimpleMap). Both give the same bytes.

#include "../../common/test_utils.h"

#include <skidloc/pipeline/mrpt_odometry.h>
#include <skidloc/pipeline/run.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace skidloc;
using namespace skidloc::pipeline;
namespace fs = std::filesystem;

TEST(MrptAppsStage, TheRunsFilesAreThoseMadeFromItsEstimatesRawlog)
{
	const std::string src = SKIDLOC_SOURCE_DIR;
	const auto dir = test::freshDir("mrpt_apps_stage");
	ReplayOptions o;
	o.rawlog = src + "/rawlogs/circle_sand.rawlog";  // 3-D clouds and planar scans
	o.config = PipelineConfig::load(src + "/config/skidloc.yaml");
	o.out_dir = (dir / "run").string();
	o.map = false;
	auto stage = std::make_shared<MrptAppsStage>(MrptAppsOutputs{
	    o.rawlog, (dir / "odometry.rawlog").string(), (dir / "scans.simplemap").string(), ""});
	o.stages.push_back(stage);
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	const auto odo = stage->odometryStats(), map = stage->simplemapStats();
	EXPECT_GT(odo.frames, 100u);
	EXPECT_GT(odo.observations, 100u);
	EXPECT_EQ(odo.states, r.summary["poses_written"].get<std::size_t>());
	EXPECT_GT(map.frames, 100u);

	const auto estimates = (dir / "run" / "estimates.rawlog").string();
	const auto odo_file = writeMrptOdometry(estimates, (dir / "odometry2.rawlog").string());
	const auto map_file = writeMrptSimpleMap(estimates, "", (dir / "scans2.simplemap").string());
	EXPECT_EQ(odo_file.frames, odo.frames);
	EXPECT_EQ(odo_file.observations, odo.observations);
	EXPECT_EQ(map_file.frames, map.frames);
	// Byte for byte (EXPECT_TRUE: a binary file's bytes are no message).
	EXPECT_TRUE(test::slurp(dir / "odometry2.rawlog") == test::slurp(dir / "odometry.rawlog"));
	EXPECT_TRUE(test::slurp(dir / "scans2.simplemap") == test::slurp(dir / "scans.simplemap"));
}
