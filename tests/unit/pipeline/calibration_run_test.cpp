// calibrate()'s result is the estimator's own online calibration, read from its estimates as
// the run goes: the same numbers the run's summary.json reports, with no estimate file written
// to be read back.

#include "../../common/test_utils.h"

#include <skidloc/pipeline/calibration_run.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace skidloc;
using namespace skidloc::pipeline;
namespace fs = std::filesystem;

TEST(CalibrationRun, TheResultIsTheEstimatorsOwnCalibrationAndCounts)
{
	const std::string src = SKIDLOC_SOURCE_DIR;
	const auto work = test::freshDir("calibration_run");
	CalibrationOptions o;
	o.rawlog = src + "/rawlogs/figure8.rawlog";
	o.config = PipelineConfig::load(src + "/config/skidloc.yaml");
	o.work_dir = work.string();
	std::atomic<bool> stop{false};
	const auto r = calibrate(o, stop);

	const auto s = nlohmann::json::parse(std::ifstream(work / "summary.json"));
	const auto& ev = s["estimator_events"];
	const auto& cal = s["calibration"];
	ASSERT_GT(ev.value("calibration_s_samples", 0u), 0u);  // figure8 turns: S was learned
	EXPECT_EQ(r.s0.samples, ev["calibration_s_samples"].get<std::size_t>());
	EXPECT_EQ(r.s1.samples, r.s0.samples);
	EXPECT_EQ(r.wheel_scale.samples, ev.value("calibration_wheel_samples", std::size_t{0}));
	EXPECT_EQ(r.track_width.samples, ev.value("calibration_track_samples", std::size_t{0}));
	EXPECT_GT(r.track_width.samples, 0u);
	EXPECT_EQ(r.s0.std, cal["s0_std"].get<double>());
	EXPECT_EQ(r.wheel_scale.std, cal["wheel_scale_std"].get<double>());
	EXPECT_EQ(r.duration, s["duration"].get<double>());
	if (r.s0.observable && !r.s0.constant_fallback)
	{
		EXPECT_EQ(r.s0.value, cal["s0"].get<double>());
	}

	EXPECT_GT(r.residual_n, 100u);
	EXPECT_GT(r.residual_rms, 0.0);
	EXPECT_LT(r.residual_rms, 0.05);  // [m]: a fitted law, not a residual of garbage
	EXPECT_FALSE(r.s_points.empty());
	EXPECT_LE(r.s_points.size(), r.residual_n / 3 + 1);  // every third turning estimate
	// What the run wrote: summary.json only (the monitor is its one file-less stage).
	for (const char* f : {"states.csv", "trajectory.tum", "estimates.rawlog", "alerts.jsonl"})
		EXPECT_FALSE(fs::exists(work / f)) << f;
	EXPECT_EQ(s["stages"], nlohmann::json::array({"slide_monitor", "calibration"}));
}
