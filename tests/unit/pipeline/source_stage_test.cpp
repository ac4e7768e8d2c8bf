// runPipeline()'s contract with its stages and sources: a stage is fed every estimate and
// reports into summary.json; a stage that throws mid-run stops the run with one line naming
// it while every other output is still committed and valid; a source that throws likewise.
// And the live source's bounded handling-time statistics.

#include <skidloc/pipeline/dds_stages.h>
#include <skidloc/pipeline/replay.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace skidloc;
using namespace skidloc::pipeline;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;

fs::path freshOut(const std::string& name)
{
	const auto d = fs::temp_directory_path() / ("skidloc_stage_test_" + name);
	fs::remove_all(d);
	return d;
}

ReplayOptions figure8(const fs::path& out)
{
	ReplayOptions o;
	o.rawlog = kSrc + "/rawlogs/figure8.rawlog";
	o.config = PipelineConfig::load(kSrc + "/config/skidloc.yaml");
	o.out_dir = out.string();
	return o;
}

std::size_t linesOf(const fs::path& p)
{
	std::ifstream f(p);
	return std::count(std::istreambuf_iterator<char>(f), {}, '\n');
}

/** Counts what it is fed; throws at estimate `throw_at` (0: never). */
class CountingStage : public Stage
{
public:
	explicit CountingStage(std::size_t throw_at = 0) : throw_at_(throw_at) {}
	std::string name() const override { return "counting"; }
	void onEstimate(const estimation::EstimatorState&) override
	{
		if (++estimates == throw_at_) throw std::runtime_error("disk quota exceeded");
	}
	void finish() override { ++finished; }
	void addToSummary(nlohmann::json& s) const override { s["counting"] = {{"seen", estimates}}; }
	std::size_t estimates = 0, finished = 0;

private:
	const std::size_t throw_at_;
};
}  // namespace

TEST(PipelineStages, AStageSeesEveryEstimateAndReportsIntoTheSummary)
{
	const auto out = freshOut("counting");
	auto o = figure8(out);
	o.map = false;
	auto stage = std::make_shared<CountingStage>();
	o.stages.push_back(stage);
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	EXPECT_EQ(stage->estimates, r.summary["poses_written"].get<std::size_t>());
	EXPECT_EQ(stage->finished, 1u);
	const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
	EXPECT_EQ(s["counting"]["seen"].get<std::size_t>(), stage->estimates);
	EXPECT_EQ(linesOf(out / "trajectory.tum"), stage->estimates + 1);  // and its header
}

TEST(PipelineStages, AStageThatThrowsStopsTheRunAndTheOtherOutputsAreCommitted)
{
	const auto out = freshOut("throwing");
	auto o = figure8(out);
	auto stage = std::make_shared<CountingStage>(1000);
	o.stages.push_back(stage);
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	EXPECT_EQ(r.error, "stage 'counting': disk quota exceeded");
	EXPECT_EQ(r.error.find('\n'), std::string::npos);
	EXPECT_EQ(stage->estimates, 1000u);  // not called again after it failed
	EXPECT_EQ(stage->finished, 0u);
	const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
	EXPECT_EQ(s["status"], "error");
	EXPECT_EQ(s["error"], r.error);
	// The run stopped there: the estimates up to the failure, and those the estimator still
	// had in hand when it was flushed, are all there, each file complete under its own name.
	const auto poses = linesOf(out / "trajectory.tum") - 1;  // its header
	EXPECT_GE(poses, 1000u);
	EXPECT_LT(poses, 1100u);
	EXPECT_EQ(linesOf(out / "states.csv") - 1, poses);
	EXPECT_EQ(s["poses_written"].get<std::size_t>(), poses);
	EXPECT_TRUE(fs::exists(out / "map.bt"));
	EXPECT_TRUE(fs::exists(out / "estimates.rawlog"));
	for (const auto& e : fs::directory_iterator(out))
		EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

namespace
{
/** A source that hands over nothing and fails. */
class FailingSource : public Source
{
public:
	std::string summaryKey() const override { return "source"; }
	std::string name() const override { return "failing"; }
	bool live() const override { return true; }
	bool complete() const override { return false; }
	SourceEnd feed(PipelineRun&, const std::atomic<bool>&) override
	{
		throw std::runtime_error("failing: the network went away");
	}
	void addToSummary(nlohmann::json& s) const override { s["failing"] = true; }
};
}  // namespace

TEST(PipelineStages, ASourceThatThrowsGivesAnErrorRunWithItsOwnSummary)
{
	const auto out = freshOut("failing_source");
	PipelineOptions o;
	o.config = PipelineConfig::load(kSrc + "/config/skidloc.yaml");
	o.out_dir = out.string();
	FailingSource src;
	std::atomic<bool> stop{false};
	const auto r = runPipeline(src, o, stop);
	EXPECT_EQ(r.error, "failing: the network went away");
	const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
	EXPECT_EQ(s["source"], "failing");
	EXPECT_EQ(s["status"], "error");
	EXPECT_TRUE(s["failing"].get<bool>());
	EXPECT_TRUE(fs::exists(out / "trajectory.tum"));
}

TEST(LatencyHistogram, QuantilesWithinOnePercentOfTheExactOnes)
{
	std::mt19937 rng(7);
	std::lognormal_distribution<double> d(std::log(20.0), 1.0);  // µs, a long tail
	LatencyHistogram h;
	std::vector<double> v;
	for (int i = 0; i < 200000; ++i)
	{
		v.push_back(d(rng));
		h.add(v.back());
	}
	std::sort(v.begin(), v.end());
	for (double q : {0.5, 0.9, 0.99, 0.999})
	{
		const double exact = v[std::size_t(q * (v.size() - 1))];
		EXPECT_NEAR(h.quantile(q), exact, 0.0101 * exact) << q;
	}
	EXPECT_EQ(h.max(), v.back());
	EXPECT_EQ(h.count(), v.size());
	EXPECT_EQ(LatencyHistogram().quantile(0.5), 0.0);
	// Outside the bins' span: clamped into the first and last, the maximum still exact.
	LatencyHistogram edge;
	edge.add(0.0);
	edge.add(5e7);
	EXPECT_EQ(edge.quantile(0.0), 0.1);
	EXPECT_EQ(edge.max(), 5e7);
}
