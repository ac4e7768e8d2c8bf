// The run's stages by role (skidloc/pipeline/stage.h): an observation filter may take
// observations before the filters after it and the estimator; a monitor returns typed events
// that the run hands to every sink, wherever the sink is in the list; a stage of no role is
// an error at the start; the run, not the stage, decides how an error is named; every sink
// is finished once, even when another fails; the input objects a sink keeps go back to the
// source's recycler.

#include "../../common/test_utils.h"

#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/pipeline/read_ahead.h>
#include <skidloc/pipeline/replay.h>  // the earlier name of run.h: still there
#include <skidloc/pipeline/run.h>

#include <mrpt/obs/CObservationIMU.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <type_traits>

using namespace skidloc;
using namespace skidloc::pipeline;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;

/** figure8 with the default list but no map (the map stage is modules/mapping's). */
ReplayOptions figure8(const std::string& name)
{
	ReplayOptions o;
	o.rawlog = kSrc + "/rawlogs/figure8.rawlog";
	o.config = PipelineConfig::load(kSrc + "/config/skidloc.yaml");
	o.out_dir = test::freshDir("roles_" + name).string();
	o.map = false;
	return o;
}

std::size_t linesOf(const std::string& p)
{
	std::ifstream f(p);
	return std::count(std::istreambuf_iterator<char>(f), {}, '\n');
}

/** Opens an alert at estimate `from` and ends it at `to` (0-based), reporting `sliding`
 *  in between. */
class WindowMonitor : public Stage, public EstimateMonitor
{
public:
	WindowMonitor(std::size_t from, std::size_t to) : from_(from), to_(to) {}
	std::string name() const override { return "window_monitor"; }
	MonitorReport check(const estimation::EstimatorState& st) override
	{
		MonitorReport r;
		const std::size_t i = n_++;
		event_.end = st.t;
		if (i == from_) event_.start = event_.raised = st.t, r.alerts.push_back({event_, true});
		if (i == to_) r.alerts.push_back({event_, false});
		r.sliding = i >= from_ && i < to_;
		return r;
	}

private:
	const std::size_t from_, to_;
	std::size_t n_ = 0;
	monitor::SlideEvent event_;
};

/** Keeps every note and alert it is handed, in order, and counts its calls. */
class RecordingSink : public Stage, public Sink
{
public:
	explicit RecordingSink(std::string name = "recording") : name_(std::move(name)) {}
	std::string name() const override { return name_; }
	void onEstimate(const estimation::EstimatorState&, const EstimateNotes& n) override
	{
		sliding.push_back(n.sliding);
	}
	void onAlert(const AlertEvent& a) override
	{
		alerts.push_back(a);
		at_estimate.push_back(sliding.size());
	}
	void finish() override { ++finished; }
	void commit() override { ++committed; }
	std::vector<bool> sliding;
	std::vector<AlertEvent> alerts;
	std::vector<std::size_t> at_estimate;  ///< estimates seen before each alert
	int finished = 0, committed = 0;

private:
	const std::string name_;
};
}  // namespace

TEST(StageRoles, AMonitorsEventsAndNoteReachEverySinkAlsoOneListedBeforeIt)
{
	auto without = figure8("monitor_without");
	auto o = figure8("monitor_with");
	auto early = std::make_shared<RecordingSink>();
	// The sink comes first in the list: it still gets the monitors' findings of each estimate
	// with that estimate, as every sink does (the built-in estimate and alert files too), and
	// `sliding` when any monitor says so.
	o.stages = {early, std::make_shared<WindowMonitor>(200, 260),
	            std::make_shared<WindowMonitor>(300, 330)};
	std::atomic<bool> stop{false};
	const auto ra = runReplay(without, stop);
	const auto rb = runReplay(o, stop);
	ASSERT_TRUE(ra.error.empty()) << ra.error;
	ASSERT_TRUE(rb.error.empty()) << rb.error;

	const auto window = [](std::size_t i)
	{ return (i >= 200 && i < 260) || (i >= 300 && i < 330); };
	ASSERT_GT(early->sliding.size(), 330u);
	for (std::size_t i = 0; i < 400; ++i)
		ASSERT_TRUE(!window(i) || early->sliding[i]) << "estimate " << i;
	ASSERT_EQ(early->alerts.size(), 4u);
	EXPECT_TRUE(early->alerts[0].started);
	EXPECT_FALSE(early->alerts[1].started);
	EXPECT_EQ(early->at_estimate[0], 200u);  // handed before the estimate they came with
	EXPECT_EQ(early->at_estimate[1], 260u);
	EXPECT_EQ(early->at_estimate[2], 300u);
	EXPECT_EQ(early->at_estimate[3], 330u);
	EXPECT_LT(early->alerts[0].event.start, early->alerts[1].event.end);

	// The built-in sinks: alerts.jsonl has the four lines more; states.csv's `slide` is 1 in
	// the windows too (wherever the slide monitor said so, or these).
	EXPECT_EQ(linesOf(o.out_dir + "/alerts.jsonl"), linesOf(without.out_dir + "/alerts.jsonl") + 4);
	const auto sa = io::CsvTable::read(without.out_dir + "/states.csv").numbers("slide");
	const auto sb = io::CsvTable::read(o.out_dir + "/states.csv").numbers("slide");
	ASSERT_EQ(sa.size(), sb.size());
	for (std::size_t i = 0; i < sb.size(); ++i)
		ASSERT_EQ(sb[i], window(i) ? 1.0 : sa[i]) << "estimate " << i;
}

namespace
{
/** Takes every IMU observation, and counts those it is offered. */
class ImuTaker : public Stage, public ObservationFilter
{
public:
	std::string name() const override { return "imu_taker"; }
	bool take(const mrpt::obs::CObservation::Ptr& o) override
	{
		++offered;
		if (!IS_CLASS(*o, mrpt::obs::CObservationIMU)) return false;
		++taken;
		return true;
	}
	std::size_t offered = 0, taken = 0;
};
}  // namespace

TEST(StageRoles, AFilterTakesObservationsFromTheFiltersAfterItAndTheEstimator)
{
	auto o = figure8("filter");
	auto first = std::make_shared<ImuTaker>(), second = std::make_shared<ImuTaker>();
	o.stages = {first, second};
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	EXPECT_GT(first->taken, 1000u);
	EXPECT_EQ(second->taken, 0u);
	EXPECT_EQ(second->offered, first->offered - first->taken);
	EXPECT_EQ(r.summary["samples"]["imu"], 0);
	EXPECT_EQ(r.fallback, "skidloc::WheelOdometry");
}

namespace
{
class NoRole : public Stage
{
public:
	std::string name() const override { return "no_role"; }
};
}  // namespace

TEST(StageRoles, AStageThatPlaysNoRoleIsAnErrorBeforeTheRunStarts)
{
	auto o = figure8("no_role");
	o.stages = {std::make_shared<NoRole>()};
	std::atomic<bool> stop{false};
	try
	{
		runReplay(o, stop);
		FAIL() << "a stage of no role was run";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_STREQ(e.what(),
		             "stage 'no_role' is none of ObservationFilter, EstimateMonitor, Sink "
		             "(skidloc/pipeline/stage.h)");
	}
	EXPECT_FALSE(fs::exists(o.out_dir + "/summary.json"));
}

namespace
{
/** Throws `E(what)` at estimate `at`, or in finish() when `at` is 0. */
template <class E>
class Thrower : public RecordingSink
{
public:
	Thrower(std::string what, std::size_t at) : RecordingSink("thrower"), what_(what), at_(at) {}
	void onEstimate(const estimation::EstimatorState& st, const EstimateNotes& n) override
	{
		RecordingSink::onEstimate(st, n);
		if (sliding.size() == at_) throw E(what_);
	}
	void finish() override
	{
		RecordingSink::finish();
		if (at_ == 0) throw E(what_);
	}

private:
	const std::string what_;
	const std::size_t at_;
};
}  // namespace

template <class E>
std::string errorOf(const std::string& name)
{
	std::atomic<bool> stop{false};
	auto o = figure8("error_" + name);
	o.stages = {std::make_shared<Thrower<E>>("x.csv: no room", 50)};
	return runReplay(o, stop).error;
}

TEST(StageRoles, TheRunNamesTheStageUnlessTheErrorNamesItsFile)
{
	EXPECT_EQ(errorOf<io::OutputError>("output"), "x.csv: no room");
	EXPECT_EQ(errorOf<io::InputError>("input"), "x.csv: no room");
	EXPECT_EQ(errorOf<io::ConfigError>("config"), "x.csv: no room");
	EXPECT_EQ(errorOf<std::runtime_error>("runtime"), "stage 'thrower': x.csv: no room");
	EXPECT_EQ(errorOf<std::logic_error>("logic"), "stage 'thrower': x.csv: no room");
}

TEST(StageRoles, EverySinkIsFinishedAndCommittedOnceWhenOneFailsToFinish)
{
	auto o = figure8("finish_fails");
	auto before = std::make_shared<RecordingSink>("before");
	auto failing = std::make_shared<Thrower<std::runtime_error>>("flush failed", 0);
	auto after = std::make_shared<RecordingSink>("after");
	o.stages = {before, failing, after};
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	EXPECT_EQ(r.error, "stage 'thrower': flush failed");
	// Each once: not again when the run, after the error, finishes what is left.
	EXPECT_EQ(before->finished, 1);
	EXPECT_EQ(failing->finished, 1);
	EXPECT_EQ(after->finished, 1);  // although the one before it failed
	EXPECT_EQ(before->committed, 1);
	EXPECT_EQ(failing->committed, 1);
	EXPECT_EQ(after->committed, 1);
	EXPECT_TRUE(fs::exists(o.out_dir + "/trajectory.tum"));  // the built-in files are kept
	EXPECT_EQ(r.summary["status"], "error");
}

namespace
{
/** figure8.rawlog's objects, read here, with a recycler of its own. */
class RecyclingSource : public Source
{
public:
	std::string summaryKey() const override { return "rawlog"; }
	std::string name() const override { return kSrc + "/rawlogs/figure8.rawlog"; }
	bool live() const override { return false; }
	bool complete() const override { return true; }
	SourceEnd feed(PipelineRun& run, const std::atomic<bool>&) override
	{
		io::RawlogReader reader(name());
		while (auto obj = reader.next()) run.handle(obj), ++fed;
		return {};
	}
	std::shared_ptr<ObjectRecycler> recycler() const override { return bin; }
	const std::shared_ptr<ObjectRecycler> bin = std::make_shared<ObjectRecycler>();
	std::size_t fed = 0;
};
}  // namespace

TEST(StageRoles, TheInputObjectsTheEstimateFilesKeepGoBackToTheSourcesRecycler)
{
	auto o = figure8("recycler");
	RecyclingSource source;
	std::atomic<bool> stop{false};
	const auto r = runPipeline(source, o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	std::vector<ObjectRecycler::Ptr> back;
	source.bin->takeAll(back);
	ASSERT_GT(source.fed, 1000u);
	EXPECT_EQ(back.size(), source.fed);  // each written to estimates.rawlog, then handed back
}

namespace
{
/** A monitor and a sink in one class: each role's calls reach it once. */
class MonitorAndSink : public Stage, public EstimateMonitor, public Sink
{
public:
	std::string name() const override { return "monitor_and_sink"; }
	void checkWheels(const estimation::WheelSpeedSample&) override { ++checked_wheels; }
	MonitorReport check(const estimation::EstimatorState&) override
	{
		++checked;
		return {};
	}
	std::vector<AlertEvent> closeAll() override
	{
		++closed;
		return {};
	}
	void onWheels(const estimation::WheelSpeedSample&) override { ++sunk_wheels; }
	void onEstimate(const estimation::EstimatorState&, const EstimateNotes&) override { ++sunk; }
	void finish() override { ++finished; }
	std::size_t checked_wheels = 0, checked = 0, closed = 0, sunk_wheels = 0, sunk = 0,
	            finished = 0;
};
}  // namespace

TEST(StageRoles, OneClassCanBeAMonitorAndASinkAndGetsEachCallOnce)
{
	auto o = figure8("monitor_and_sink");
	auto both = std::make_shared<MonitorAndSink>();
	o.stages = {both};
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	EXPECT_EQ(both->checked_wheels, r.wheel_samples);
	EXPECT_EQ(both->sunk_wheels, r.wheel_samples);
	EXPECT_EQ(both->checked, r.summary["poses_written"].get<std::size_t>());
	EXPECT_EQ(both->sunk, both->checked);
	EXPECT_EQ(both->closed, 1u);
	EXPECT_EQ(both->finished, 1u);
	EXPECT_EQ(r.summary["stages"].back(), "monitor_and_sink");  // listed once
	EXPECT_EQ(r.summary["stages"].size(), 4u);  // after the monitor, the two files (no map)
}

// Code written against the earlier names still builds.
static_assert(std::is_same_v<ReplayResult, RunResult>);
