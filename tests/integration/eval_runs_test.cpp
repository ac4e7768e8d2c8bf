// `skidloc eval --runs` on two simulated runs replayed with the default config: the JSON's
// shape and sanity, the text and Markdown forms, and its bad input.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kExe = quote(SKIDLOC_EXE);

/** figure8 with `seed`, replayed with the default config into DIR/out<seed>. */
fs::path simulateAndReplay(const fs::path& dir, int seed)
{
	const auto rawlog = dir / ("fig8_" + std::to_string(seed) + ".rawlog");
	const auto out = dir / ("out" + std::to_string(seed));
	const auto s = run(kExe + " sim --quiet --scenario figure8 --seed " + std::to_string(seed) +
	                   " --out " + quote(rawlog.string()));
	EXPECT_EQ(s.exit_code, 0) << s.output;
	const auto r = run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog.string()) +
	                   " --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return out;
}
}  // namespace

TEST(EvalRuns, TwoSimulatedRunsGiveSaneStatistics)
{
	const auto dir = freshDir("eval_runs");
	const auto a = simulateAndReplay(dir, 1), b = simulateAndReplay(dir, 2);
	const std::string runs = " --runs " + quote(a.string()) + " " + quote(b.string());
	const auto r = run(kExe + " eval --json" + runs);
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = json::parse(r.output.substr(0, r.output.rfind('}') + 1));
	ASSERT_EQ(j["runs"].size(), 2u);
	for (const auto& run : j["runs"])
	{
		EXPECT_EQ(run["scenario"], "figure8");
		EXPECT_GT(run["ate_rmse"].get<double>(), 0.0);
		EXPECT_LT(run["ate_rmse"].get<double>(), 1.0);  // a 20 m drive
		EXPECT_EQ(run["yaw_source"], "truth.csv");
		ASSERT_TRUE(run["nees"].is_object()) << run.dump();
		EXPECT_GT(run["nees"]["samples"].get<int>(), 1000);
		EXPECT_GT(run["nees"]["mean"].get<double>(), 0.0);
		EXPECT_TRUE(run["slides"].is_object());
	}
	const auto& s = j["summary"];
	EXPECT_EQ(s["n"], 2);
	const double median = s["ate_rmse"]["median"].get<double>();
	EXPECT_TRUE(std::isfinite(median));
	// Two runs: the median is their mean, the 90th percentile 0.9 of the way to the larger.
	const double a1 = j["runs"][0]["ate_rmse"], a2 = j["runs"][1]["ate_rmse"];
	EXPECT_NEAR(median, (a1 + a2) / 2, 1e-12);
	EXPECT_NEAR(s["ate_rmse"]["p90"].get<double>(), std::min(a1, a2) + 0.9 * std::abs(a1 - a2),
	            1e-12);
	EXPECT_EQ(s["nees_mean"]["n"], 2);
	ASSERT_TRUE(s["nees_test"].is_object()) << s.dump();
	EXPECT_EQ(s["nees_test"]["runs"], 2);
	EXPECT_GT(s["nees_test"]["times"].get<int>(), 1000);
	EXPECT_NEAR(s["nees_test"]["band"][0].get<double>(), 1.237 / 2, 1e-3);  // χ²_6(0.025)/2
	EXPECT_TRUE(s["slides"].is_object());

	const auto md = run(kExe + " eval --markdown --names fig8" + runs);
	ASSERT_EQ(md.exit_code, 0) << md.output;
	EXPECT_EQ(md.output.rfind("| fig8 | 2 | ", 0), 0u) << md.output;
	const auto text = run(kExe + " eval" + runs);
	ASSERT_EQ(text.exit_code, 0) << text.output;
	EXPECT_NE(text.output.find("summary of 2 runs"), std::string::npos) << text.output;
	EXPECT_NE(text.output.find("2-run NEES test"), std::string::npos) << text.output;
}

TEST(EvalRuns, BadFoldersAreOneLineNamingThem)
{
	const auto dir = freshDir("eval_runs_bad");
	fs::create_directories(dir / "empty");
	const auto none = run(kExe + " eval --runs " + quote((dir / "empty").string()));
	EXPECT_NE(none.exit_code, 0);
	EXPECT_NE(none.err.find((dir / "empty").string() + ": no summary.json"), std::string::npos)
	    << none.err;
	EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
	// summary.json names a rawlog without ground truth beside it.
	fs::create_directories(dir / "nogt");
	std::ofstream(dir / "nogt" / "summary.json") << R"({"rawlog": "/nonexistent/x.rawlog"})";
	const auto nogt = run(kExe + " eval --runs " + quote((dir / "nogt").string()));
	EXPECT_NE(nogt.exit_code, 0);
	EXPECT_NE(nogt.err.find("/nonexistent/x.gt.tum"), std::string::npos) << nogt.err;
	EXPECT_NE(nogt.err.find((dir / "nogt").string()), std::string::npos) << nogt.err;
	// --runs excludes --gt; without either there is nothing to do.
	EXPECT_NE(run(kExe + " eval --runs a --gt b").exit_code, 0);
	EXPECT_NE(run(kExe + " eval --json").exit_code, 0);
}
