// `skidloc label-slides` through the real executable, black box, against its specification
// (issue 33, docs/howto-slide-alerts.md "Labels from a reference", its --help): labels that
// match the simulator's true slides on the committed drives and that `eval --slides` reads;
// reference gaps and jumps skipped and counted, never labelled; a reference's latency taken out;
// a reference on another time base or in a sensor's or turned body frame, and a missing or
// malformed input file, one error line with a non-zero exit that leaves --out as it was
// (written under a temporary name and renamed); another world frame the same labels.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
std::string rawlogs(const std::string& name)
{
	return kSrc + "/rawlogs/" + name;
}

/** skidloc with arguments, bounded in time (a hang fails the test instead of blocking it). */
CommandResult exe(const std::string& args)
{
	return run("timeout 120 " + quote(SKIDLOC_EXE) + " " + args);
}

CommandResult labelSlides(const std::string& gt, const std::string& rawlog, const fs::path& out,
                          const std::string& extra = "", bool quiet = true)
{
	return exe("label-slides" + std::string(quiet ? " --quiet" : "") + " --gt " + quote(gt) +
	           " --rawlog " + quote(rawlog) + " --out " + quote(out.string()) + extra);
}

using Interval = std::pair<double, double>;

std::vector<Interval> intervals(const json& j, const char* key = "intervals")
{
	std::vector<Interval> v;
	for (const auto& i : j.at(key)) v.emplace_back(i.at("start").get<double>(), i.at("end"));
	return v;
}

bool overlaps(const Interval& a, const Interval& b)
{
	return a.first < b.second && b.first < a.second;
}

/** The share of `of` that overlaps at least one interval of `by` (1 when `of` is empty). */
double shareOverlapped(const std::vector<Interval>& of, const std::vector<Interval>& by)
{
	if (of.empty()) return 1.0;
	const auto n =
	    std::count_if(of.begin(), of.end(),
	                  [&](const Interval& a) {
		                  return std::any_of(by.begin(), by.end(),
		                                     [&](const Interval& b) { return overlaps(a, b); });
	                  });
	return static_cast<double>(n) / static_cast<double>(of.size());
}

json readJson(const fs::path& p)
{
	return json::parse(slurp(p));
}

/** One pose of a TUM file: t x y z qx qy qz qw. */
struct Pose
{
	double t, x, y, z, qx, qy, qz, qw;
};

std::vector<Pose> readTum(const std::string& path)
{
	std::ifstream f(path);
	std::vector<Pose> poses;
	for (std::string line; std::getline(f, line);)
	{
		if (line.empty() || line[0] == '#') continue;
		std::istringstream s(line);
		Pose p{};
		s >> p.t >> p.x >> p.y >> p.z >> p.qx >> p.qy >> p.qz >> p.qw;
		if (s) poses.push_back(p);
	}
	EXPECT_GT(poses.size(), 100u) << path;
	return poses;
}

void writeTum(const fs::path& path, const std::vector<Pose>& poses)
{
	std::ofstream f(path);
	f << "# timestamp tx ty tz qx qy qz qw\n";
	for (const auto& p : poses)
		f << std::fixed << std::setprecision(4) << p.t << std::setprecision(9) << ' ' << p.x << ' '
		  << p.y << ' ' << p.z << ' ' << p.qx << ' ' << p.qy << ' ' << p.qz << ' ' << p.qw << '\n';
}

double yaw(const Pose& p)
{
	return std::atan2(2 * (p.qw * p.qz + p.qx * p.qy), 1 - 2 * (p.qy * p.qy + p.qz * p.qz));
}

/** a * b as quaternions (x, y, z, w). */
void multiply(double ax, double ay, double az, double aw, double bx, double by, double bz,
              double bw, Pose& out)
{
	out.qw = aw * bw - ax * bx - ay * by - az * bz;
	out.qx = aw * bx + ax * bw + ay * bz - az * by;
	out.qy = aw * by - ax * bz + ay * bw + az * bx;
	out.qz = aw * bz + ax * by - ay * bx + az * bw;
}

const double kT0 = 1700000000.0;  // the simulator's time base

int lines(const std::string& s)
{
	return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/** The contract for bad input: a non-zero exit (not a signal or a hang), one line on stderr
 *  (naming `what` when given), and nothing at --out. False when it did not fail at all. */
bool expectOneLineError(const CommandResult& r, const fs::path& out, const std::string& what = "")
{
	if (r.exit_code <= 0)  // 0: it succeeded; -1: killed by a signal
	{
		ADD_FAILURE() << "expected one error line and a non-zero exit, got exit " << r.exit_code
		              << "; the command said: " << r.output;
		return false;
	}
	EXPECT_NE(r.exit_code, 124) << "timed out: " << r.output;
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
	if (!what.empty())
	{
		EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
	}
	EXPECT_FALSE(fs::exists(out)) << out;
	return true;
}

/** The names of the files in `dir`. */
std::vector<std::string> listing(const fs::path& dir)
{
	std::vector<std::string> names;
	for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
	std::sort(names.begin(), names.end());
	return names;
}

/** A failing run on `gt` (with the kin_strip rawlog unless `rawlog` is given): one error line
 *  naming `what`; no --out file is created in an empty folder (nor a temporary left there),
 *  and an existing --out file keeps its bytes. */
void expectFailsCleanly(const std::string& name, const std::string& gt, const std::string& what,
                        const std::string& rawlog = rawlogs("kin_strip.rawlog"),
                        const std::string& extra = "")
{
	SCOPED_TRACE(name);
	const auto empty = freshDir("label_slides_fail_" + name);
	const auto out = empty / "x.slides.json";
	if (!expectOneLineError(labelSlides(gt, rawlog, out, extra, false), out, what)) return;
	EXPECT_TRUE(listing(empty).empty()) << "left behind: " << listing(empty).front();

	const auto full = freshDir("label_slides_fail_existing_" + name);
	const auto existing = full / "x.slides.json";
	const std::string before = R"({"intervals": [{"start": 1, "end": 2}], "mark": "before"})";
	std::ofstream(existing) << before;
	const auto r = labelSlides(gt, rawlog, existing, extra, false);
	EXPECT_GT(r.exit_code, 0) << r.output;
	ASSERT_TRUE(fs::exists(existing));
	EXPECT_EQ(slurp(existing), before);
	EXPECT_EQ(listing(full), std::vector<std::string>{"x.slides.json"});
}

/** `gt` labelled against kin_strip's rawlog into `out`, and the file read; fails the test
 *  (and gives null) when the command does not succeed. */
json labelKinStrip(const fs::path& gt, const fs::path& out, const std::string& extra = "")
{
	const auto r = labelSlides(gt.string(), rawlogs("kin_strip.rawlog"), out, extra);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return r.exit_code == 0 ? readJson(out) : json();
}

/** The gap and jump counts of a slides file. */
void expectCounts(const json& j, int gaps, int jumps)
{
	EXPECT_EQ(j.at("reference_gaps"), gaps) << j.dump(2);
	EXPECT_EQ(j.at("reference_jumps"), jumps) << j.dump(2);
}
}  // namespace

TEST(LabelSlides, KinStripLabelsAreTheTrueSlidesAndEvalReadsThem)
{
	const auto dir = freshDir("label_slides_kin_strip");
	const auto out = dir / "kin_strip.slides.json";
	const auto r = labelSlides(rawlogs("kin_strip.gt.tum"), rawlogs("kin_strip.rawlog"), out);
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = readJson(out);
	const auto labels = intervals(j);
	const auto truth = intervals(readJson(rawlogs("kin_strip.slides.json")));
	ASSERT_EQ(truth.size(), 5u);  // README: 5 slides on the strip
	ASSERT_FALSE(labels.empty()) << j.dump(2);
	for (const auto& [a, b] : labels) EXPECT_LT(a, b);
	EXPECT_GE(shareOverlapped(truth, labels), 0.8) << j.dump(2);  // recall
	EXPECT_GE(shareOverlapped(labels, truth), 0.8) << j.dump(2);  // precision
	// A clean reference: nothing skipped.
	EXPECT_EQ(j.at("reference_gaps"), 0);
	EXPECT_EQ(j.at("reference_jumps"), 0);
	EXPECT_TRUE(j.at("skipped").is_array());
	EXPECT_TRUE(j.at("skipped").empty());

	// `eval --slides` reads the labels as the true slides.
	const auto rep = dir / "replay";
	const auto rr = exe("replay --quiet --no-map --rawlog " + quote(rawlogs("kin_strip.rawlog")) +
	                    " --out " + quote(rep.string()));
	ASSERT_EQ(rr.exit_code, 0) << rr.output;
	const auto e = exe("eval --json --gt " + quote(rawlogs("kin_strip.gt.tum")) + " --est " +
	                   quote((rep / "trajectory.tum").string()) + " --slides " +
	                   quote(out.string()) + " --alerts " + quote((rep / "alerts.jsonl").string()));
	ASSERT_EQ(e.exit_code, 0) << e.output;
	const auto score = json::parse(e.output.substr(0, e.output.size() - e.err.size()));
	EXPECT_EQ(score.at("slides").at("true_slides").get<std::size_t>(), labels.size()) << e.output;
}

TEST(LabelSlides, CircleSandLabelsAreItsSandSlides)
{
	const auto out = freshDir("label_slides_circle_sand") / "circle_sand.slides.json";
	const auto r = labelSlides(rawlogs("circle_sand.gt.tum"), rawlogs("circle_sand.rawlog"), out);
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = readJson(out);
	const auto labels = intervals(j);
	const auto truth = intervals(readJson(rawlogs("circle_sand.slides.json")));
	ASSERT_EQ(truth.size(), 9u);
	EXPECT_GE(shareOverlapped(truth, labels), 0.8) << j.dump(2);
	EXPECT_GE(shareOverlapped(labels, truth), 0.8) << j.dump(2);
}

TEST(LabelSlides, FewOrNoLabelsWhereNothingSlides)
{
	for (const std::string name : {"figure8", "straight", "kin_figure8"})
	{
		ASSERT_TRUE(intervals(readJson(rawlogs(name + ".slides.json"))).empty()) << name;
		const auto out = freshDir("label_slides_quiet_" + name) / (name + ".slides.json");
		const auto r = labelSlides(rawlogs(name + ".gt.tum"), rawlogs(name + ".rawlog"), out);
		ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
		const auto j = readJson(out);
		EXPECT_LE(intervals(j).size(), 1u) << name << ": " << j.dump(2);
	}
}

TEST(LabelSlides, AReferenceGapIsSkippedAndCountedNeverLabelled)
{
	// 2 s cut out of kin_strip's reference in the middle of its second true slide
	// (12.06-16.08 s), where a labeller that bridged the gap would label.
	const auto dir = freshDir("label_slides_gap");
	auto poses = readTum(rawlogs("kin_strip.gt.tum"));
	const double cut_from = kT0 + 13.0, cut_to = kT0 + 15.0;
	poses.erase(std::remove_if(poses.begin(), poses.end(),
	                           [&](const Pose& p) { return p.t >= cut_from && p.t < cut_to; }),
	            poses.end());
	double before = 0, after = 0;  // the poses either side of the gap
	for (const auto& p : poses)
		if (p.t < cut_from)
			before = p.t;
		else if (after == 0)
			after = p.t;
	ASSERT_GT(after - before, 2.0);
	const auto gt = dir / "gap.gt.tum";
	writeTum(gt, poses);

	const auto out = dir / "gap.slides.json";
	const auto j = labelKinStrip(gt, out);
	ASSERT_FALSE(j.is_null());
	expectCounts(j, 1, 0);
	const auto skipped = intervals(j, "skipped");
	ASSERT_EQ(skipped.size(), 1u) << j.dump(2);
	EXPECT_EQ(j.at("skipped")[0].value("reason", ""), "gap") << j.dump(2);
	EXPECT_LE(skipped[0].first, before) << j.dump(2);
	EXPECT_GE(skipped[0].second, after) << j.dump(2);
	EXPECT_GE(j.at("skipped_time").get<double>(), after - before) << j.dump(2);
	for (const auto& l : intervals(j))
		EXPECT_FALSE(overlaps(l, skipped[0]))
		    << "label " << l.first - kT0 << "-" << l.second - kT0 << " s in the skipped "
		    << skipped[0].first - kT0 << "-" << skipped[0].second - kT0 << " s";
	// The rest is still labelled: most true slides outside the gap are found.
	EXPECT_GE(shareOverlapped(intervals(readJson(rawlogs("kin_strip.slides.json"))), intervals(j)),
	          0.8)
	    << j.dump(2);
}

namespace
{
/** kin_strip's reference moved `by` m sideways to the body over `over` s from `at` (an ICP
 *  relocalisation), and staying moved. */
fs::path jumpedReference(const fs::path& dir, double at, double over, double by)
{
	auto poses = readTum(rawlogs("kin_strip.gt.tum"));
	const auto near = std::min_element(poses.begin(), poses.end(),
	                                   [&](const Pose& a, const Pose& b)
	                                   { return std::abs(a.t - at) < std::abs(b.t - at); });
	const double lateral = yaw(*near) + M_PI / 2;
	for (auto& p : poses)
	{
		const double k = std::clamp((p.t - at) / over, 0.0, 1.0);
		p.x += k * by * std::cos(lateral);
		p.y += k * by * std::sin(lateral);
	}
	const auto gt = dir / "jump.gt.tum";
	writeTum(gt, poses);
	return gt;
}
}  // namespace

TEST(LabelSlides, AReferenceJumpIsSkippedAndCountedNeverLabelled)
{
	// ICP relocalisations at 25 s (no true slide there): 0.5 m over 0.2 s, and 1 m over 0.1 s
	// (three samples of the 30 Hz reference, each a jump by its speed: one jump).
	for (const auto& [over, by] : {std::pair{0.2, 0.5}, std::pair{0.1, 1.0}})
	{
		SCOPED_TRACE(by);
		const auto dir = freshDir("label_slides_jump_" + std::to_string(by));
		const double at = kT0 + 25.0;
		const auto gt = jumpedReference(dir, at, over, by);
		const Interval jump{at, at + over};
		const auto out = dir / "jump.slides.json";
		const auto j = labelKinStrip(gt, out);
		ASSERT_FALSE(j.is_null());
		expectCounts(j, 0, 1);
		const auto skipped = intervals(j, "skipped");
		ASSERT_EQ(skipped.size(), 1u) << j.dump(2);
		EXPECT_EQ(j.at("skipped")[0].value("reason", ""), "jump") << j.dump(2);
		EXPECT_LE(skipped[0].first, jump.first) << j.dump(2);
		EXPECT_GE(skipped[0].second, jump.second) << j.dump(2);
		for (const auto& l : intervals(j))
			EXPECT_FALSE(overlaps(l, skipped[0]) || overlaps(l, jump))
			    << "label " << l.first - kT0 << "-" << l.second - kT0 << " s at the jump";
		EXPECT_GE(
		    shareOverlapped(intervals(readJson(rawlogs("kin_strip.slides.json"))), intervals(j)),
		    0.8)
		    << j.dump(2);
	}

	// The check above can fail: with jumps not skipped, one is labelled a slide.
	const auto dir = freshDir("label_slides_jump_unskipped");
	const Interval jump{kT0 + 25.0, kT0 + 25.2};
	const auto unskipped = dir / "unskipped.slides.json";
	const auto u = labelSlides(jumpedReference(dir, jump.first, 0.2, 0.5).string(),
	                           rawlogs("kin_strip.rawlog"), unskipped, " --max-jump 100");
	ASSERT_EQ(u.exit_code, 0) << u.output;
	const auto labels = intervals(readJson(unskipped));
	EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
	                        [&](const Interval& l) { return overlaps(l, jump); }))
	    << slurp(unskipped);
}

TEST(LabelSlides, AReferenceAtAnotherRateIsLabelledToo)
{
	// kin_strip's 30 Hz reference at 10 Hz: no gap, no jump, the same slides.
	const auto dir = freshDir("label_slides_rate");
	const auto all = readTum(rawlogs("kin_strip.gt.tum"));
	std::vector<Pose> poses;
	for (std::size_t i = 0; i < all.size(); i += 3) poses.push_back(all[i]);
	const auto gt = dir / "rate.gt.tum";
	writeTum(gt, poses);
	const auto out = dir / "rate.slides.json";
	const auto j = labelKinStrip(gt, out);
	ASSERT_FALSE(j.is_null());
	expectCounts(j, 0, 0);
	const auto truth = intervals(readJson(rawlogs("kin_strip.slides.json")));
	EXPECT_GE(shareOverlapped(truth, intervals(j)), 0.8) << j.dump(2);
	EXPECT_GE(shareOverlapped(intervals(j), truth), 0.8) << j.dump(2);
}

TEST(LabelSlides, AReferenceOnAnotherTimeBaseIsOneErrorAndWritesNothing)
{
	const auto dir = freshDir("label_slides_time_base");
	auto poses = readTum(rawlogs("kin_strip.gt.tum"));
	for (auto& p : poses) p.t += 1e6;
	const auto gt = dir / "shifted.gt.tum";
	writeTum(gt, poses);
	expectFailsCleanly("time_base", gt.string(), "do not overlap");
}

TEST(LabelSlides, AMissingOrMalformedInputFileIsOneErrorNamingIt)
{
	const auto dir = freshDir("label_slides_bad_input");
	const std::string gt = rawlogs("kin_strip.gt.tum");

	const auto missing = dir / "missing.gt.tum";
	expectFailsCleanly("missing_gt", missing.string(), "missing.gt.tum");

	const auto garbage = dir / "garbage.gt.tum";
	std::ofstream(garbage) << "hello world\nthis is not a TUM trajectory\n";
	expectFailsCleanly("garbage_gt", garbage.string(), "garbage.gt.tum");

	// A good file with one line cut short in the middle.
	const auto broken = dir / "broken.gt.tum";
	{
		std::ifstream in(gt);
		std::ofstream o(broken);
		int n = 0;
		for (std::string line; std::getline(in, line); ++n)
			o << (n == 600 ? line.substr(0, line.size() / 3) : line) << '\n';
	}
	expectFailsCleanly("broken_gt", broken.string(), "broken.gt.tum");

	const auto empty = dir / "empty.gt.tum";
	std::ofstream(empty).flush();
	expectFailsCleanly("empty_gt", empty.string(), "empty.gt.tum");

	expectFailsCleanly("missing_rawlog", gt, "missing.rawlog", (dir / "missing.rawlog").string());
	const auto bad_rawlog = dir / "garbage.rawlog";
	std::ofstream(bad_rawlog) << "not a rawlog, not gzip either\n";
	expectFailsCleanly("garbage_rawlog", gt, "garbage.rawlog", bad_rawlog.string());

	expectFailsCleanly("missing_robot", gt, "missing_robot.yaml", rawlogs("kin_strip.rawlog"),
	                   " --robot " + quote((dir / "missing_robot.yaml").string()));
	const auto bad_robot = dir / "bad_robot.yaml";
	std::ofstream(bad_robot) << "wheel_radius: [1, 2\n  - ::\n";
	expectFailsCleanly("bad_robot", gt, "bad_robot.yaml", rawlogs("kin_strip.rawlog"),
	                   " --robot " + quote(bad_robot.string()));
}

TEST(LabelSlides, AReferenceInAnotherWorldFrameLabelsTheSame)
{
	// Every pose of kin_strip's reference turned 90 deg about z and moved 100 m. The labels
	// come from body-frame velocities, which another world frame leaves as they are: the same
	// labels (docs/howto-slide-alerts.md, "Labels from a reference"). The frames that do change
	// them, a sensor's or a turned body frame, are errors (the next test).
	const auto dir = freshDir("label_slides_world_frame");
	auto poses = readTum(rawlogs("kin_strip.gt.tum"));
	const double s = std::sin(M_PI / 4), c = std::cos(M_PI / 4);
	for (auto& p : poses)
	{
		const double x = p.x, y = p.y;
		p.x = -y + 100.0;
		p.y = x + 100.0;
		multiply(0, 0, s, c, p.qx, p.qy, p.qz, p.qw, p);
	}
	const auto gt = dir / "world.gt.tum";
	writeTum(gt, poses);
	const auto out = dir / "world.slides.json", ref_out = dir / "original.slides.json";
	ASSERT_EQ(labelSlides(gt.string(), rawlogs("kin_strip.rawlog"), out).exit_code, 0);
	ASSERT_EQ(
	    labelSlides(rawlogs("kin_strip.gt.tum"), rawlogs("kin_strip.rawlog"), ref_out).exit_code,
	    0);
	const auto a = intervals(readJson(out)), b = intervals(readJson(ref_out));
	ASSERT_EQ(a.size(), b.size());
	ASSERT_FALSE(a.empty());
	for (std::size_t i = 0; i < a.size(); ++i)
	{
		EXPECT_NEAR(a[i].first, b[i].first, 0.06) << i;
		EXPECT_NEAR(a[i].second, b[i].second, 0.06) << i;
	}
}

namespace
{
/** kin_strip's reference with its stamps `late` s after the motion. */
fs::path lateReference(const fs::path& dir, double late)
{
	auto poses = readTum(rawlogs("kin_strip.gt.tum"));
	for (auto& p : poses) p.t += late;
	const auto gt = dir / "late.gt.tum";
	writeTum(gt, poses);
	return gt;
}
}  // namespace

TEST(LabelSlides, AReferencesLatencyIsTakenOutAndItsLabelsAreOnTheRawlogsClock)
{
	// A lidar-ICP reference stamped 0.3 s after the motion (the Warthog's: 0.28-0.38 s): the
	// labeller moves its stamps back by what aligns its yaw rate with the gyro's, reports it,
	// and labels on the rawlog's clock, as it labels the reference without the latency.
	const auto dir = freshDir("label_slides_latency");
	const auto out = dir / "late.slides.json", ref_out = dir / "original.slides.json";
	ASSERT_EQ(
	    labelSlides(lateReference(dir, 0.3).string(), rawlogs("kin_strip.rawlog"), out).exit_code,
	    0);
	ASSERT_EQ(
	    labelSlides(rawlogs("kin_strip.gt.tum"), rawlogs("kin_strip.rawlog"), ref_out).exit_code,
	    0);
	const auto j = readJson(out), k = readJson(ref_out);
	EXPECT_NEAR(j.at("time_offset").get<double>(), k.at("time_offset").get<double>() - 0.3, 0.02)
	    << j.dump(2);
	EXPECT_GT(j.at("time_offset_correlation").get<double>(), 0.9);
	EXPECT_EQ(j.at("time_offset_source"), "estimated");
	const auto a = intervals(j), b = intervals(k);
	ASSERT_EQ(a.size(), b.size()) << j.dump(2);
	for (std::size_t i = 0; i < a.size(); ++i)
	{
		EXPECT_NEAR(a[i].first, b[i].first, 0.1) << i;
		EXPECT_NEAR(a[i].second, b[i].second, 0.1) << i;
	}
	// --time-offset sets the shift instead: 0 keeps the stamps, and the labels move by 0.3 s.
	const auto given = dir / "given.slides.json";
	ASSERT_EQ(labelSlides(lateReference(dir, 0.3).string(), rawlogs("kin_strip.rawlog"), given,
	                      " --time-offset 0")
	              .exit_code,
	          0);
	const auto g = readJson(given);
	EXPECT_EQ(g.at("time_offset").get<double>(), 0.0);
	EXPECT_EQ(g.at("time_offset_source"), "given");
	EXPECT_TRUE(g.at("time_offset_correlation").is_null());
	ASSERT_FALSE(intervals(g).empty());
	EXPECT_NEAR(intervals(g).front().first, b.front().first + 0.3, 0.15);
}

TEST(LabelSlides, AReferenceSecondsOffTheRawlogsClockIsAnotherTimeBase)
{
	// 3 s off (the time ranges still overlap): one error line, naming the shift it found.
	const auto dir = freshDir("label_slides_time_base_seconds");
	expectFailsCleanly("seconds_off", lateReference(dir, 3.0).string(), "--max-time-offset");
	// ... unless --max-time-offset admits it.
	const auto out = dir / "admitted.slides.json";
	const auto r = labelSlides(lateReference(dir, 3.0).string(), rawlogs("kin_strip.rawlog"), out,
	                           " --max-time-offset 4");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NEAR(readJson(out).at("time_offset").get<double>(), -3.0, 0.05);
	// A --time-offset that is no number is one error naming the option, and a
	// --max-time-offset out of its range is refused.
	expectFailsCleanly("bad_time_offset", rawlogs("kin_strip.gt.tum"), "--time-offset",
	                   rawlogs("kin_strip.rawlog"), " --time-offset soon");
	// (a usage error, as every command's: CLI11's message and "Run with --help")
	const auto range = dir / "range.slides.json";
	const auto u = labelSlides(rawlogs("kin_strip.gt.tum"), rawlogs("kin_strip.rawlog"), range,
	                           " --max-time-offset 1e6", false);
	EXPECT_GT(u.exit_code, 0) << u.output;
	EXPECT_NE(u.err.find("--max-time-offset"), std::string::npos) << u.err;
	EXPECT_FALSE(fs::exists(range));
}

TEST(LabelSlides, AReferenceInASensorsOrATurnedBodyFrameIsOneError)
{
	// The frames docs/howto-slide-alerts.md names: z down (the yaw rate is minus the gyro's),
	// and a frame turned 90 deg on the robot (its heading is not its direction of travel).
	const auto dir = freshDir("label_slides_body_frame");
	const auto poses = readTum(rawlogs("kin_strip.gt.tum"));

	auto zdown = poses;  // turned 180 deg about x
	for (auto& p : zdown)
	{
		p.y = -p.y;
		p.z = -p.z;
		multiply(1, 0, 0, 0, p.qx, p.qy, p.qz, p.qw, p);
		multiply(p.qx, p.qy, p.qz, p.qw, -1, 0, 0, 0, p);
	}
	const auto zdown_gt = dir / "zdown.gt.tum";
	writeTum(zdown_gt, zdown);
	expectFailsCleanly("z_down", zdown_gt.string(), "yaw rate is");

	auto turned = poses;  // the body's frame turned 90 deg about its z
	const double s = std::sin(M_PI / 4), c = std::cos(M_PI / 4);
	for (auto& p : turned) multiply(p.qx, p.qy, p.qz, p.qw, 0, 0, s, c, p);
	const auto turned_gt = dir / "turned.gt.tum";
	writeTum(turned_gt, turned);
	expectFailsCleanly("turned_body", turned_gt.string(), "heading is");
}
