// runPipeline()'s contract with its stages and sources: a stage is fed every estimate and
// reports into summary.json; a stage that throws mid-run stops the run with one line naming
// it while every other output is still committed and valid; a source that throws likewise.
// And the live source's bounded handling-time statistics.

#include "../../common/test_utils.h"

#include <skidloc/dds/dds_stages.h>
#include <skidloc/io/csv_table.h>
#include <skidloc/mapping/register.h>
#include <skidloc/pipeline/run.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

using namespace skidloc;
using namespace skidloc::pipeline;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
/** The default `pipeline:` has the occupancy map: registered by libskidloc_mapping, which this
 *  program (replay_test) calls nothing else of. */
const bool kMappingRegistered = (skidloc::mapping::registerClasses(), true);

/** A fresh output folder, removed at exit when every test passed (test_utils.h). */
fs::path freshOut(const std::string& name)
{
	return test::freshDir("stage_" + name);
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
class CountingStage : public Stage, public Sink
{
public:
	explicit CountingStage(std::size_t throw_at = 0) : throw_at_(throw_at) {}
	std::string name() const override { return "counting"; }
	void onEstimate(const estimation::EstimatorState&, const EstimateNotes&) override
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

/** Keeps the `sliding` note of every estimate it is handed. */
class NotesStage : public Stage, public Sink
{
public:
	std::string name() const override { return "notes"; }
	void onEstimate(const estimation::EstimatorState&, const EstimateNotes& n) override
	{
		sliding.push_back(n.sliding);
	}
	std::vector<bool> sliding;
};

TEST(PipelineStages, AStageOfCodeGetsTheMonitorsSlideNoteWithEachEstimate)
{
	// kin_strip crosses a slippery strip: states.csv's `slide` is 1 on part of it. A stage of
	// code, after the monitor, is handed the same note with the same estimate.
	const auto out = freshOut("notes");
	auto o = figure8(out);
	o.rawlog = kSrc + "/rawlogs/kin_strip.rawlog";
	o.map = false;
	auto stage = std::make_shared<NotesStage>();
	o.stages.push_back(stage);
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	const auto slide = io::CsvTable::read((out / "states.csv").string()).numbers("slide");
	ASSERT_EQ(stage->sliding.size(), slide.size());
	std::size_t on = 0;
	for (std::size_t i = 0; i < slide.size(); ++i)
	{
		ASSERT_EQ(stage->sliding[i], slide[i] == 1) << "estimate " << i;
		on += stage->sliding[i];
	}
	EXPECT_GT(on, 100u);  // the strip's slide was noted, not a run of all-false
	EXPECT_LT(on, slide.size());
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
	skidloc::dds::LatencyHistogram h;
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
	EXPECT_EQ(skidloc::dds::LatencyHistogram().quantile(0.5), 0.0);
	// Outside the bins' span: clamped into the first and last, the maximum still exact.
	skidloc::dds::LatencyHistogram edge;
	edge.add(0.0);
	edge.add(5e7);
	EXPECT_EQ(edge.quantile(0.0), 0.1);
	EXPECT_EQ(edge.max(), 5e7);
}

// The run's own stages as a list (`pipeline:`): the default list is what runs without one,
// a list can drop stages, and entries are checked like `stages:`.
namespace
{
std::string slurpFile(const fs::path& p)
{
	std::ifstream f(p, std::ios::binary);
	return {std::istreambuf_iterator<char>(f), {}};
}

StageConfig entry(const std::string& cls, std::size_t i)
{
	StageConfig sc;
	sc.class_name = cls;
	sc.path = "pipeline[" + std::to_string(i) + "]";
	return sc;
}

std::vector<StageConfig> list(const std::vector<std::string>& classes)
{
	std::vector<StageConfig> l;
	for (const auto& c : classes) l.push_back(entry(c, l.size()));
	return l;
}

ReplayOptions circleSand(const fs::path& out)
{
	auto o = figure8(out);
	o.rawlog = kSrc + "/rawlogs/circle_sand.rawlog";
	return o;
}

/** Counts every call of each kind. */
class CallCounter : public Stage, public ObservationFilter, public Sink
{
public:
	std::string name() const override { return "call_counter"; }
	void onInput(const mrpt::serialization::CSerializable::Ptr&, const RawBytes&) override
	{
		++inputs;
	}
	bool take(const mrpt::obs::CObservation::Ptr&) override
	{
		++observations;
		return false;
	}
	void onWheels(const estimation::WheelSpeedSample&) override { ++wheels; }
	void onEstimate(const estimation::EstimatorState&, const EstimateNotes&) override
	{
		++estimates;
	}
	void onAlert(const AlertEvent&) override { ++alerts; }
	std::size_t inputs = 0, observations = 0, wheels = 0, estimates = 0, alerts = 0;
};
}  // namespace

/** config/skidloc.yaml with `extra` appended, written into `dir` (robot.yaml by its path). */
PipelineConfig defaultConfigWith(const fs::path& dir, const std::string& extra)
{
	fs::create_directories(dir);
	std::string text = slurpFile(kSrc + "/config/skidloc.yaml");
	const std::string robot = "robot: robot.yaml";
	text.replace(text.find(robot), robot.size(), "robot: " + kSrc + "/config/robot.yaml");
	std::ofstream(dir / "c.yaml") << text << extra;
	return PipelineConfig::load((dir / "c.yaml").string());
}

std::set<std::string> filesIn(const fs::path& d)
{
	std::set<std::string> names;
	for (const auto& e : fs::directory_iterator(d)) names.insert(e.path().filename().string());
	return names;
}

TEST(PipelineList, TheDefaultListWrittenOutWritesEveryFileAsWithoutIt)
{
	const auto a = freshOut("list_implicit"), b = freshOut("list_explicit");
	auto oa = circleSand(a), ob = circleSand(b);
	ASSERT_FALSE(oa.config.pipeline);
	// The four stages written out in a config file, parsed like any other.
	ob.config = defaultConfigWith(freshOut("list_explicit_cfg"),
	                              "pipeline:\n"
	                              "  - class_name: skidloc::SlideMonitorStage\n"
	                              "  - class_name: skidloc::EstimateFilesStage\n"
	                              "  - {class_name: skidloc::AlertFileStage}\n"
	                              "  - {class_name: skidloc::OccupancyMapStage, params: {}}\n");
	ASSERT_TRUE(ob.config.pipeline);
	std::atomic<bool> stop{false};
	const auto ra = runReplay(oa, stop), rb = runReplay(ob, stop);
	ASSERT_TRUE(ra.error.empty()) << ra.error;
	ASSERT_TRUE(rb.error.empty()) << rb.error;
	const auto names = filesIn(a);
	EXPECT_EQ(names, filesIn(b));
	EXPECT_EQ(names.size(), 8u);  // trajectory, states, estimates.rawlog, alerts, 3 map files,
	                              // summary
	for (const auto& n : names)
		if (n != "summary.json")
		{
			EXPECT_EQ(slurpFile(a / n), slurpFile(b / n)) << n;
		}
	// summary.json too, but for what measures the machine and the config's name.
	auto sa = ra.summary, sb = rb.summary;
	for (auto* s : {&sa, &sb})
	{
		for (const char* k : {"wall_time", "realtime_factor", "config"}) s->erase(k);
		for (const char* k : {"insertion_seconds", "points_per_second"}) (*s)["mapping"].erase(k);
	}
	EXPECT_EQ(sa, sb);
	EXPECT_GT(ra.summary["alerts"].get<int>(), 5);  // circle_sand's sand slides
}

TEST(PipelineList, DroppingTheMonitorAndTheMapperLeavesTheEstimatesAsTheyWere)
{
	const auto a = freshOut("list_full"), b = freshOut("list_files_only");
	auto oa = circleSand(a), ob = circleSand(b);
	oa.map = false;
	ob.config.pipeline = list({"skidloc::EstimateFilesStage"});
	auto counter = std::make_shared<CallCounter>();
	ob.stages.push_back(counter);
	std::atomic<bool> stop{false};
	const auto ra = runReplay(oa, stop), rb = runReplay(ob, stop);
	ASSERT_TRUE(ra.error.empty()) << ra.error;
	ASSERT_TRUE(rb.error.empty()) << rb.error;
	// The estimator does not depend on the monitor: the same trajectory.
	EXPECT_EQ(slurpFile(a / "trajectory.tum"), slurpFile(b / "trajectory.tum"));
	for (const char* f : {"alerts.jsonl", "map.bt", "map.ot", "occupancy.csv"})
		EXPECT_FALSE(fs::exists(b / f)) << f;
	EXPECT_FALSE(rb.summary.contains("alerts"));
	EXPECT_FALSE(rb.summary.contains("mapping"));
	// summary.json says what ran: the mapper of the default list, idle with --no-map, is not
	// among them.
	EXPECT_EQ(ra.summary["stages"],
	          nlohmann::json::parse(R"(["slide_monitor", "estimate_files", "alert_file"])"));
	EXPECT_EQ(rb.summary["stages"], nlohmann::json::parse(R"(["estimate_files", "call_counter"])"));
	// states.csv: the slide flag is what the monitor found; without it, never set.
	std::ifstream fa(a / "states.csv"), fb(b / "states.csv");
	std::string la, lb, header;
	std::getline(fa, header), std::getline(fb, lb);
	std::size_t col = 0;
	for (std::size_t p = 0; p < header.find(",slide,"); p = header.find(',', p + 1)) ++col;
	std::size_t rows = 0, sliding = 0;
	while (std::getline(fa, la) && std::getline(fb, lb))
	{
		std::stringstream sa(la), sb(lb);
		std::string ca, cb;
		for (std::size_t k = 0; k <= col; ++k) std::getline(sa, ca, ','), std::getline(sb, cb, ',');
		sliding += ca == "1";
		EXPECT_EQ(cb, "0") << "row " << rows;
		++rows;
	}
	EXPECT_GT(sliding, 100u) << "the full pipeline flags the slides of circle_sand";
	EXPECT_EQ(rows, rb.summary["poses_written"].get<std::size_t>());
	// A stage of code after the list sees every input, observation, wheel sample, estimate.
	EXPECT_EQ(counter->inputs, rb.summary["objects_read"].get<std::size_t>());
	EXPECT_EQ(counter->observations, rb.summary["observations"].get<std::size_t>());
	EXPECT_EQ(counter->wheels, rb.summary["samples"]["wheel_speeds"].get<std::size_t>());
	EXPECT_EQ(counter->estimates, rows);
}

TEST(PipelineList, TheMapperTakesTheRangeScansFromTheStagesAfterIt)
{
	const auto out = freshOut("list_mapper_takes");
	auto o = circleSand(out);
	auto counter = std::make_shared<CallCounter>();
	o.stages.push_back(counter);
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	const auto scans = r.summary["mapping"]["observations"].get<std::size_t>();
	ASSERT_GT(scans, 0u);
	EXPECT_EQ(counter->observations + scans, r.summary["observations"].get<std::size_t>());
}

namespace
{
/** What runReplay() throws for `o` when the run cannot start ("" when it ran). */
std::string startError(const ReplayOptions& o)
{
	std::atomic<bool> stop{false};
	try
	{
		runReplay(o, stop);
	}
	catch (const std::exception& e)
	{
		return e.what();
	}
	return "";
}
}  // namespace

TEST(PipelineList, EntriesAreCheckedLikeStages)
{
	{
		auto o = figure8(freshOut("list_unknown"));
		o.config.pipeline = list({"skidloc::EstimateFilesStage", "skidloc::Nope"});
		const auto m = startError(o);
		ASSERT_FALSE(m.empty()) << "an unknown class ran";
		EXPECT_NE(m.find("key 'pipeline[1].class_name': 'skidloc::Nope' is not a registered "
		                 "stage"),
		          std::string::npos)
		    << m;
		EXPECT_NE(m.find("skidloc::SlideMonitorStage"), std::string::npos) << m;
	}
	{
		// The default config has `monitor:`: the entry's params as well are one place too many.
		auto o = figure8(freshOut("list_twice"));
		auto e = entry("skidloc::SlideMonitorStage", 0);
		e.params["residual_raise"] = 0.05;
		e.has_params = true;
		o.config.pipeline = std::vector<StageConfig>{e};
		const auto m = startError(o);
		ASSERT_FALSE(m.empty()) << "monitor parameters given twice ran";
		EXPECT_NE(m.find("key 'pipeline[0].params': the parameters are also given in `monitor:`"),
		          std::string::npos)
		    << m;
	}
	{
		// Without `monitor:`, the entry's params are the monitor's, checked key by key.
		auto o = figure8(freshOut("list_bad_param"));
		o.config.monitor = mrpt::containers::yaml::Map();
		auto e = entry("skidloc::SlideMonitorStage", 0);
		e.params["residual_rasie"] = 0.05;
		e.has_params = true;
		o.config.pipeline = std::vector<StageConfig>{e};
		const auto m = startError(o);
		ASSERT_FALSE(m.empty()) << "a misspelt monitor parameter ran";
		EXPECT_NE(m.find("pipeline[0].params.residual_rasie"), std::string::npos) << m;
	}
}

TEST(PipelineList, TheMonitorsParamsInItsEntryActLikeTheMonitorSection)
{
	const auto a = freshOut("list_section"), b = freshOut("list_entry");
	auto oa = circleSand(a), ob = circleSand(b);
	oa.map = ob.map = false;
	oa.config.monitor["residual_raise"] = 0.06;  // not the default: the params must arrive
	auto e = entry("skidloc::SlideMonitorStage", 0);
	e.params = oa.config.monitor;
	e.has_params = true;
	ob.config.monitor = mrpt::containers::yaml::Map();
	ob.config.pipeline = std::vector<StageConfig>{e, entry("skidloc::AlertFileStage", 1)};
	std::atomic<bool> stop{false};
	const auto ra = runReplay(oa, stop), rb = runReplay(ob, stop);
	ASSERT_TRUE(ra.error.empty()) << ra.error;
	ASSERT_TRUE(rb.error.empty()) << rb.error;
	EXPECT_EQ(slurpFile(a / "alerts.jsonl"), slurpFile(b / "alerts.jsonl"));
	EXPECT_FALSE(fs::exists(b / "trajectory.tum"));  // no estimate files in that list

	// And the default threshold gives other alerts: the entry's params were used.
	const auto c = freshOut("list_default_params");
	auto oc = circleSand(c);
	oc.map = false;
	ASSERT_TRUE(runReplay(oc, stop).error.empty());
	EXPECT_NE(slurpFile(a / "alerts.jsonl"), slurpFile(c / "alerts.jsonl"));
}

namespace
{
/** Throws when it is handed an alert. */
class AlertRefuser : public Stage, public Sink
{
public:
	std::string name() const override { return "alert_refuser"; }
	void onAlert(const AlertEvent&) override { throw std::runtime_error("no room for alerts"); }
};
}  // namespace

TEST(PipelineList, AStageFailingOnAnAlertIsNamedNotTheMonitorThatHandedItOn)
{
	const auto out = freshOut("list_alert_refuser");
	auto o = circleSand(out);
	o.map = false;
	o.stages.push_back(std::make_shared<AlertRefuser>());
	std::atomic<bool> stop{false};
	const auto r = runReplay(o, stop);
	EXPECT_EQ(r.error, "stage 'alert_refuser': no room for alerts");
	// The alert file, before it in the list, has the alert it refused.
	EXPECT_GE(linesOf(out / "alerts.jsonl"), 1u);
	EXPECT_EQ(r.summary["status"], "error");
}

TEST(PipelineList, ABuiltInStageListedTwiceIsAnErrorNamingTheEntry)
{
	auto o = figure8(freshOut("list_duplicate"));
	o.config.stages = {entry("skidloc::OccupancyMapStage", 0)};
	o.config.stages[0].path = "stages[0]";
	const auto m = startError(o);
	ASSERT_FALSE(m.empty()) << "two mappers ran";
	EXPECT_NE(m.find("key 'stages[0].class_name': 'skidloc::OccupancyMapStage' is already "
	                 "pipeline[3] (of the default `pipeline:`)"),
	          std::string::npos)
	    << m;
}

TEST(PipelineList, FilesAnEarlierRunLeftInTheFolderAreNamedNotTakenForThisRuns)
{
	const auto out = freshOut("list_reused_folder");
	std::atomic<bool> stop{false};
	const auto earlier = [](const nlohmann::json& summary)
	{
		std::set<std::string> names;
		for (const auto& w : summary.value("warnings", nlohmann::json::array()))
			if (w.get<std::string>().find("is an earlier run's") != std::string::npos)
				names.insert(
				    fs::path(w.get<std::string>().substr(0, w.get<std::string>().find(' ')))
				        .filename()
				        .string());
		return names;
	};
	auto full = figure8(out);
	ASSERT_TRUE(runReplay(full, stop).error.empty());
	const auto again = runReplay(full, stop);  // the same pipeline again: all its own
	ASSERT_TRUE(again.error.empty());
	EXPECT_TRUE(earlier(again.summary).empty()) << again.summary["warnings"];
	auto files = figure8(out);
	files.config.pipeline = list({"skidloc::EstimateFilesStage"});
	const auto r = runReplay(files, stop);
	ASSERT_TRUE(r.error.empty()) << r.error;
	EXPECT_EQ(earlier(r.summary),
	          (std::set<std::string>{"alerts.jsonl", "map.bt", "map.ot", "occupancy.csv"}));
	// Said in summary.json too, and nothing of the earlier run removed.
	const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
	EXPECT_EQ(earlier(s), earlier(r.summary));
	EXPECT_TRUE(fs::exists(out / "map.bt"));
}

TEST(PipelineList, ConfigFileListsParse)
{
	const auto dir = freshOut("list_yaml");
	fs::create_directories(dir);
	const auto cfg = dir / "c.yaml";
	std::ofstream(cfg)
	    << "robot: " << kSrc << "/config/robot.yaml\n"
	    << "pipeline:\n"
	    << "  - class_name: skidloc::SlideMonitorStage\n"
	    << "  - {class_name: skidloc::OccupancyMapStage, params: {resolution: 0.1}}\n"
	    << "stages:\n"
	    << "  - {class_name: skidloc::DdsPublisher}\n";
	const auto c = PipelineConfig::load(cfg.string());
	ASSERT_TRUE(c.pipeline);
	ASSERT_EQ(c.pipeline->size(), 2u);
	EXPECT_EQ((*c.pipeline)[0].class_name, "skidloc::SlideMonitorStage");
	EXPECT_FALSE((*c.pipeline)[0].has_params);
	EXPECT_EQ((*c.pipeline)[1].path, "pipeline[1]");
	EXPECT_TRUE((*c.pipeline)[1].has_params);
	EXPECT_EQ(c.stages.size(), 1u);
	EXPECT_EQ(c.pipelineStages().size(), 2u);
	// Without `pipeline:`, the default list.
	std::ofstream(cfg) << "robot: " << kSrc << "/config/robot.yaml\n";
	const auto d = PipelineConfig::load(cfg.string());
	EXPECT_FALSE(d.pipeline);
	std::vector<std::string> names;
	for (const auto& sc : d.pipelineStages()) names.push_back(sc.class_name);
	EXPECT_EQ(names,
	          (std::vector<std::string>{"skidloc::SlideMonitorStage", "skidloc::EstimateFilesStage",
	                                    "skidloc::AlertFileStage", "skidloc::OccupancyMapStage"}));
}
