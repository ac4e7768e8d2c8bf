// Bad input of every class of issue 18, through the real executable: each one is a clean
// one-line error naming the file (and key, line or object index) with a non-zero exit, never a
// crash, a hang or gigabytes of memory.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <regex>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kFigure8 = kSrc + "/rawlogs/figure8.rawlog";
const std::string kConfig = kSrc + "/config/skidloc.yaml";
const std::string kRobot = kSrc + "/config/robot.yaml";

/** skidloc with arguments, bounded in time (a hang fails the test instead of blocking it). */
CommandResult exe(const std::string& args)
{
	return run("timeout 120 " + quote(SKIDLOC_EXE) + " " + args);
}

int lines(const std::string& s)
{
	return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/** The contract for bad input: non-zero exit (not a signal), one line on stderr naming `what`. */
void expectOneLineError(const CommandResult& r, const std::string& what,
                        const std::string& also = "")
{
	EXPECT_EQ(r.exit_code, 1) << r.output;
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
	if (!also.empty())
	{
		EXPECT_NE(r.err.find(also), std::string::npos) << r.err;
	}
}

/** Peak resident memory of any child process waited for so far [MB]. */
double childrenPeakMb()
{
	rusage u{};
	getrusage(RUSAGE_CHILDREN, &u);
	return u.ru_maxrss / 1024.0;
}

/** `text` with the first match of `re` replaced (the test fails if there is none). */
std::string edit(std::string text, const std::string& re, const std::string& by)
{
	const std::regex r(re, std::regex::multiline);
	EXPECT_TRUE(std::regex_search(text, r)) << re;
	return std::regex_replace(text, r, by, std::regex_constants::format_first_only);
}

std::string write(const fs::path& p, const std::string& text)
{
	std::ofstream(p, std::ios::binary) << text;
	return p.string();
}

/** A copy of the pipeline config with `re` replaced, whose robot: still resolves. */
std::string config(const fs::path& dir, const std::string& name, const std::string& re,
                   const std::string& by)
{
	std::string text = edit(slurp(kConfig), "^robot: robot.yaml", "robot: " + kRobot);
	return write(dir / name, edit(text, re, by));
}

/** figure8.rawlog decompressed. */
std::string figure8Bytes(const fs::path& dir)
{
	const auto raw = dir / "f8.raw";
	EXPECT_EQ(run("gzip -dc " + quote(kFigure8) + " > " + quote(raw.string())).exit_code, 0);
	return slurp(raw);
}

std::string gzipped(const fs::path& dir, const std::string& name, const std::string& bytes)
{
	const auto raw = write(dir / (name + ".raw"), bytes);
	const auto out = (dir / name).string();
	EXPECT_EQ(run("gzip -c " + quote(raw) + " > " + quote(out)).exit_code, 0);
	return out;
}

void putU32(std::string& b, std::size_t at, std::uint32_t v)
{
	for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

std::string replayArgs(const std::string& rawlog, const fs::path& out,
                       const std::string& extra = "")
{
	return "replay --quiet --rawlog " + quote(rawlog) + " --out " + quote(out.string()) + " " +
	       extra;
}

void expectNoTemporaries(const fs::path& dir)
{
	if (!fs::exists(dir)) return;
	for (const auto& e : fs::directory_iterator(dir))
		EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left: " << e.path();
}
}  // namespace

// 1. A large occupancy box crashed the mapping thread (SIGSEGV, exit 139).
TEST(Hardening, MappingExtentsAreBoundedAndTheLargestAllowedRuns)
{
	const auto dir = freshDir("hard_map");
	const auto box = config(dir, "box.yaml", "^  occupancy_box: 2.0", "  occupancy_box: 5000");
	expectOneLineError(exe(replayArgs(kFigure8, dir / "o1", "--config " + quote(box))), box,
	                   "mapping.occupancy_box");
	const auto z = config(dir, "z.yaml", "^  occupancy_z_max: 2.0", "  occupancy_z_max: 3000");
	expectOneLineError(exe(replayArgs(kFigure8, dir / "o2", "--config " + quote(z))), z,
	                   "mapping.occupancy_z_max");
	const auto res = config(dir, "res.yaml", "^  resolution: 0.1", "  resolution: 0.001");
	expectOneLineError(exe(replayArgs(kFigure8, dir / "o3", "--config " + quote(res))), res,
	                   "mapping.resolution");

	std::string text = edit(slurp(box), "occupancy_box: 5000", "occupancy_box: 50");
	text = edit(text, "occupancy_z_min: 0.1", "occupancy_z_min: -50");
	text = edit(text, "occupancy_z_max: 2.0", "occupancy_z_max: 50");
	const auto largest = write(dir / "largest.yaml", text);
	const auto r = exe(replayArgs(kFigure8, dir / "o4", "--config " + quote(largest)));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(json::parse(slurp(dir / "o4" / "summary.json"))["status"], "ok");
	expectNoTemporaries(dir / "o4");
}

// 2. Corrupt length fields allocated gigabytes; FIFOs and devices hung.
TEST(Hardening, CorruptLengthFieldsStopAtTheObjectCapNamingTheObject)
{
	const auto dir = freshDir("hard_len");
	const std::string bytes = figure8Bytes(dir);
	const std::string points = "mrpt::maps::CSimplePointsMap",
	                  cloud = "mrpt::obs::CObservationPointCloud";
	const auto p = bytes.find(points), c = bytes.find(cloud);
	ASSERT_NE(p, std::string::npos);
	ASSERT_NE(c, std::string::npos);
	ASSERT_EQ(bytes.substr(c + cloud.size() + 1, 9), std::string("\x05\0\0\0lidar", 9));
	std::string count = bytes, label = bytes;
	putU32(count, p + points.size() + 1, 0x7fffffff);  // point count: 2^31 (8 GB of floats)
	putU32(label, c + cloud.size() + 1, 0x7ffffff0);   // sensor label length: 2 GB
	for (const auto& [name, data] : {std::pair{"count.rawlog", count}, {"label.rawlog", label}})
	{
		const auto file = gzipped(dir, name, data);
		const auto r = exe(replayArgs(file, dir / ("out_" + std::string(name))));
		expectOneLineError(r, file + ": object #2 needs more than 256 MB", "--max-object-mb");
	}
	EXPECT_LT(childrenPeakMb(), 1024) << "peak memory of a child";
	// A raised cap is the user's choice: the same object is then read until its data ends.
	const auto r = exe(replayArgs(dir / "label.rawlog", dir / "o_big", "--max-object-mb 4096"));
	EXPECT_EQ(r.exit_code, 1) << r.output;
	EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(Hardening, NonRegularFilesAreOneLineErrorsNamingThem)
{
	const auto dir = freshDir("hard_fifo");
	const auto fifo = (dir / "fifo").string();
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
	for (const std::string& bad : {fifo, std::string("/dev/zero"), std::string("/dev/null")})
	{
		expectOneLineError(exe(replayArgs(bad, dir / "o")), bad, "not a regular");
		expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--robot " + bad)), bad,
		                   "not a regular");
		expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--config " + bad)), bad,
		                   "not a regular");
		expectOneLineError(exe("stability --robot " + bad), bad, "not a regular");
		expectOneLineError(
		    exe("eval --gt " + bad + " --est " + quote(kSrc) + "/rawlogs/figure8.gt.tum"), bad,
		    "not a regular");
	}
}

// 3. A gzip rawlog without its end replayed as "ok" with half the data.
TEST(Hardening, TruncatedGzipRawlogsAreErrorsOrWithAllowTruncatedAWarning)
{
	const auto dir = freshDir("hard_trunc");
	const std::string gz = slurp(kFigure8);
	for (std::size_t keep : {std::size_t(1), std::size_t(10), std::size_t(200), gz.size() / 2,
	                         gz.size() - 4, gz.size() - 1})
	{
		const auto file =
		    write(dir / ("cut" + std::to_string(keep) + ".rawlog"), gz.substr(0, keep));
		const auto r = exe(replayArgs(file, dir / "o"));
		expectOneLineError(r, file + ": truncated", "gzip stream");
	}
	const auto half = (dir / ("cut" + std::to_string(gz.size() / 2) + ".rawlog")).string();
	const auto r = exe(replayArgs(half, dir / "allowed", "--allow-truncated"));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.err.find("warning: " + half + ": truncated"), std::string::npos) << r.err;
	const json s = json::parse(slurp(dir / "allowed" / "summary.json"));
	EXPECT_EQ(s["status"], "truncated");
	EXPECT_GT(s["poses_written"].get<int>(), 100);
	// The complete file is still "ok".
	const auto ok = exe(replayArgs(kFigure8, dir / "whole", "--allow-truncated"));
	EXPECT_EQ(ok.exit_code, 0) << ok.output;
	EXPECT_EQ(json::parse(slurp(dir / "whole" / "summary.json"))["status"], "ok");
}

// 4. YAML parser errors were printed without the file and the rest of the file dropped.
TEST(Hardening, YamlErrorsAreFatalNamingFileAndLine)
{
	const auto dir = freshDir("hard_yaml");
	struct Case
	{
		const char *name, *re, *by, *said;
	};
	for (const Case& c :
	     {Case{"tab", "^  participant_profile", "\t participant_profile", ": tab"},
	      Case{"abc", "^reorder_window:.*$", "reorder_window: a: b", ": invalid YAML"},
	      Case{"dup", "^reorder_window:", "reorder_window: 0.05\nreorder_window:",
	           ": duplicate key 'reorder_window'"},
	      Case{"indent", "^  robot_id: skidloc", "    robot_id: skidloc", ": invalid YAML"},
	      Case{"dupnested", "^  odom_frame: odom", "  odom_frame: odom\n  odom_frame: map",
	           ": duplicate key 'odom_frame'"}})
	{
		const auto file = config(dir, std::string(c.name) + ".yaml", c.re, c.by);
		// The line of the edit's last line (the second of a duplicate).
		const std::string text = slurp(file), by = c.by;
		const auto pos =
		    by.find('\n') == std::string::npos ? text.find(by) : text.find(by) + by.rfind('\n') + 1;
		ASSERT_NE(text.find(by), std::string::npos);
		const std::string said =
		    ":" + std::to_string(std::count(text.begin(), text.begin() + pos, '\n') + 1) + c.said;
		expectOneLineError(exe("stability --config " + quote(file)), file + said);
		expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--config " + quote(file))),
		                   file + said);
	}
	// A key of the wrong kind names the key.
	const auto kind =
	    config(dir, "kind.yaml", "^  # sensor_labels.*$", "  sensor_labels: [[1, 2]]");
	expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--config " + quote(kind))), kind,
	                   "mapping.sensor_labels");
}

// 5. Absurd robot numbers, an unvalidated dds: section, an unregistered fallback passed.
TEST(Hardening, NonsenseValuesAreRejectedByEveryCommandThatLoadsTheConfig)
{
	const auto dir = freshDir("hard_values");
	const std::string robot = slurp(kRobot);
	for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
	         {"wheel_radius", "1e-300"},
	         {"wheel_radius", "1e300"},
	         {"mass", "1e-300"},
	         {"encoder_ticks_per_rev", "9200000000000000000"},
	         {"  a1", "1e300"},
	         {"yaw_inertia", "1e300"},
	         {"max_wheel_speed", "1e300"}})
	{
		const auto file =
		    write(dir / "robot.yaml", edit(robot, "^" + key + ":.*$", key + ": " + value));
		std::string k = key.substr(key.find_first_not_of(' '));
		if (k == "a1") k = "s_model.a1";
		expectOneLineError(exe("stability --robot " + quote(file)), file, "key '" + k + "'");
		expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--robot " + quote(file))), file,
		                   "key '" + k + "'");
	}
	const auto domain = config(dir, "domain.yaml", "^  robot_id: skidloc",
	                           "  robot_id: skidloc\n  domain_id: 9999");
	const auto unknown =
	    config(dir, "unknown.yaml", "^  robot_id: skidloc", "  robot_id: skidloc\n  bogus: 1");
	const auto fallback =
	    config(dir, "fallback.yaml", "^fallback_estimator:.*$", "fallback_estimator: acme::Nope");
	for (const auto& [file, key] : {std::pair{domain, "dds.domain_id"},
	                                {unknown, "dds.bogus"},
	                                {fallback, "fallback_estimator"}})
	{
		expectOneLineError(exe(replayArgs(kFigure8, dir / "o", "--config " + quote(file))), file,
		                   key);
		expectOneLineError(exe("stability --config " + quote(file)), file, key);
	}
}

// 6. eval scored shuffled or constant timestamps; fit returned null coefficients.
TEST(Hardening, EvalAndFitInputsAreCheckedNamingFileAndLine)
{
	const auto dir = freshDir("hard_eval");
	const std::string gt = kSrc + "/rawlogs/figure8.gt.tum";
	std::vector<std::string> rows;
	{
		std::ifstream in(gt);
		for (std::string l; std::getline(in, l);) rows.push_back(l);
	}
	ASSERT_GT(rows.size(), 100u);
	std::size_t d = 0;  // the first data row
	while (rows[d].empty() || rows[d][0] == '#') ++d;
	ASSERT_LT(d, 10u);
	const auto file = [&](const std::string& name, std::vector<std::string> r)
	{
		std::string t;
		for (const auto& l : r) t += l + "\n";
		return write(dir / name, t);
	};
	const auto at = [](const std::string& row, int col, const std::string& v)
	{
		std::istringstream ss(row);
		std::vector<std::string> c(8);
		for (auto& x : c) ss >> x;
		c[col] = v;
		std::string out;
		for (const auto& x : c) out += (out.empty() ? "" : " ") + x;
		return out;
	};
	auto equal = rows, swapped = rows, zero = rows, nan = rows, extra = rows;
	for (std::size_t i = d + 1; i < equal.size(); ++i)
		equal[i] = at(equal[i], 0, rows[d].substr(0, rows[d].find(' ')));
	std::swap(swapped[50], swapped[51]);
	zero[60] = at(at(at(at(zero[60], 4, "0"), 5, "0"), 6, "0"), 7, "0");
	nan[70] = at(nan[70], 1, "nan");
	extra[80] += " 1.0";
	const auto est = (dir / "est.tum").string();
	fs::copy_file(gt, est);
	for (const auto& [name, r, line] : {std::tuple{"equal.tum", equal, int(d) + 2},
	                                    {"swapped.tum", swapped, 52},
	                                    {"zero.tum", zero, 61},
	                                    {"nan.tum", nan, 71},
	                                    {"extra.tum", extra, 81}})
	{
		const auto f = file(name, r);
		expectOneLineError(exe("eval --gt " + quote(f) + " --est " + quote(est)),
		                   f + ": line " + std::to_string(line) + ":");
		expectOneLineError(exe("eval --gt " + quote(gt) + " --est " + quote(f)),
		                   f + ": line " + std::to_string(line) + ":");
	}

	// fit: a non-finite gamma, time going back, and data that determine no model.
	std::vector<std::string> truth;
	{
		std::ifstream in(kSrc + "/rawlogs/figure8.truth.csv");
		for (std::string l; std::getline(in, l);) truth.push_back(l);
	}
	const auto header = truth[0];
	const auto gammaCol = [&]
	{
		std::size_t n = 0;
		for (std::size_t p = 0; p < header.find(",gamma,"); ++p) n += header[p] == ',';
		return n + 1;
	}();
	const auto setCell = [](std::string row, std::size_t col, const std::string& v)
	{
		std::size_t b = 0;
		for (std::size_t k = 0; k < col; ++k) b = row.find(',', b) + 1;
		const auto e = row.find(',', b);
		return row.replace(b, e - b, v);
	};
	auto badGamma = truth, back = truth;
	badGamma[40] = setCell(badGamma[40], gammaCol, "inf");
	std::swap(back[30], back[31]);
	const auto g = file("gamma.csv", badGamma), b = file("back.csv", back);
	expectOneLineError(exe("fit --truth " + quote(g)), g + ": line 41: gamma");
	expectOneLineError(exe("fit --truth " + quote(b)), b + ": line 32: t does not increase");
	std::vector<std::string> flat{header};
	for (std::size_t i = 1; i < truth.size(); ++i)
		flat.push_back(setCell(truth[i], gammaCol, "0.5"));
	expectOneLineError(exe("fit --truth " + quote(file("flat.csv", flat))), "same |gamma|");
	// S of the wrong sign everywhere: the fit ran off to 1e34 coefficients (exit 0).
	const auto sCol = [&]
	{
		std::size_t n = 0;
		for (std::size_t p = 0; p < header.find(",S,"); ++p) n += header[p] == ',';
		return n + 1;
	}();
	std::vector<std::string> negative{header};
	for (std::size_t i = 1; i < truth.size(); ++i)
	{
		std::istringstream row(truth[i]);
		std::string cell;
		for (std::size_t k = 0; k <= sCol && std::getline(row, cell, ','); ++k)
		{
		}
		negative.push_back(cell == "nan" ? truth[i] : setCell(truth[i], sCol, "-" + cell));
	}
	expectOneLineError(exe("fit --truth " + quote(file("negative.csv", negative))),
	                   "fit: no usable S model");
}

// 7. alerts.jsonl was written in place; sim ignored SIGINT.
TEST(Hardening, AKilledRerunLeavesThePreviousRunsOutputsIntact)
{
	const auto dir = freshDir("hard_kill");
	const auto out = dir / "out";
	const std::string rawlog = kSrc + "/rawlogs/circle_sand.rawlog";
	ASSERT_EQ(exe(replayArgs(rawlog, out)).exit_code, 0);
	const std::string alerts = slurp(out / "alerts.jsonl"), summary = slurp(out / "summary.json");
	ASSERT_FALSE(alerts.empty());
	const auto r = run("{ " + quote(SKIDLOC_EXE) + " " + replayArgs(rawlog, out) +
	                   " & pid=$!; for i in $(seq 200); do ls " + quote(out.string()) +
	                   "/*.tmp-* >/dev/null 2>&1 && break; sleep 0.01; done; kill -KILL $pid; "
	                   "wait $pid; echo rc=$?; }");
	EXPECT_NE(r.output.find("rc=137"), std::string::npos) << r.output;
	EXPECT_EQ(slurp(out / "alerts.jsonl"), alerts);
	EXPECT_EQ(slurp(out / "summary.json"), summary);
}

TEST(Hardening, SimStopsOnSigintAndSigtermWritingNothing)
{
	const auto dir = freshDir("hard_sim");
	for (const char* sig : {"INT", "TERM"})
	{
		const auto out = dir / sig / "x.rawlog";
		const auto r = run("{ " + quote(SKIDLOC_EXE) + " sim --quiet --scenario figure8 --out " +
		                   quote(out.string()) + " & pid=$!; for i in $(seq 500); do ls " +
		                   quote(out.parent_path().string()) +
		                   "/*.tmp-* >/dev/null 2>&1 && break; sleep 0.01; done; kill -" + sig +
		                   " $pid; wait $pid; echo rc=$?; }");
		EXPECT_NE(r.output.find("rc=130"), std::string::npos) << r.output;
		EXPECT_NE(r.err.find("[sim] interrupted"), std::string::npos) << r.err;
		for (const auto& e : fs::directory_iterator(out.parent_path()))
			ADD_FAILURE() << sig << ": left " << e.path();
	}
}

TEST(Hardening, SigintAtTheStartIsAStopNotADeath)
{
	// The contract at any moment: exit 0 with valid outputs, or 130 having written nothing
	// under a final name. (The handler is installed before the libraries' initialisers; a
	// background job of a non-interactive shell starts with SIGINT ignored, so early signals
	// may also just be lost: the run then ends "ok".)
	const auto dir = freshDir("hard_early");
	for (const char* delay : {"0.01", "0.05", "0.1", "0.2"})
	{
		const auto out = dir / delay;
		const auto r =
		    run("{ " + quote(SKIDLOC_EXE) + " " + replayArgs(kFigure8, out) + " & pid=$!; sleep " +
		        delay + "; kill -INT $pid; wait $pid; echo rc=$?; }");
		const bool clean = r.output.find("rc=0") != std::string::npos;
		EXPECT_TRUE(clean || r.output.find("rc=130") != std::string::npos) << r.output;
		if (clean)
		{
			const json s = json::parse(slurp(out / "summary.json"));
			EXPECT_TRUE(s["status"] == "interrupted" || s["status"] == "ok") << s["status"];
		}
		else
			for (const char* f : {"summary.json", "trajectory.tum", "alerts.jsonl", "map.bt"})
				EXPECT_FALSE(fs::exists(out / f)) << "killed, yet wrote " << f;
		expectNoTemporaries(out);
	}
}

// 8. Smaller ones: OctoMap's own message before ours; NaN polygon vertices, a start at 1e300.
TEST(Hardening, SmallerOnes)
{
	const auto dir = freshDir("hard_small");
	ASSERT_EQ(exe(replayArgs(kFigure8, dir / "o")).exit_code, 0);
	const std::string bt = slurp(dir / "o" / "map.bt");
	const auto cut = write(dir / "cut.bt", bt.substr(0, bt.size() / 2));
	expectOneLineError(exe("eval-map --map " + quote(cut) + " --world figure8"), cut,
	                   "cannot read OctoMap");
	expectOneLineError(exe("eval-map --map /dev/zero --world figure8"), "/dev/zero",
	                   "not a regular");

	const std::string scenario = slurp(kSrc + "/config/scenarios/circle_sand.yaml");
	const auto nan = write(dir / "nan.yaml", edit(scenario, R"(\[0\.85, -2\.5\])", "[nan, -2.5]"));
	expectOneLineError(exe("sim --quiet --scenario " + quote(nan) + " --out " +
	                       quote((dir / "s1" / "x.rawlog").string())),
	                   nan, "polygon");
	const auto far = write(dir / "far.yaml", scenario + "start: {x: 1e300}\n");
	expectOneLineError(exe("sim --quiet --scenario " + quote(far) + " --out " +
	                       quote((dir / "s2" / "x.rawlog").string())),
	                   far, "start.x");
	const auto longer = write(dir / "long.yaml", edit(scenario, "^duration:.*$", "duration: 1e12"));
	expectOneLineError(exe("sim --quiet --scenario " + quote(longer) + " --out " +
	                       quote((dir / "s3" / "x.rawlog").string())),
	                   longer, "key 'duration': must be at most 86400");
}
