// `skidloc run --config F`: one config file with its `source:` is the whole run. With a
// skidloc::RawlogSource it is `replay` (every output file the same bytes), its params are
// checked like a stage's, and a config without a source says what it needs.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kExe = quote(SKIDLOC_EXE);

/** config/skidloc.yaml with its robot by absolute path and `extra` appended. */
fs::path configWith(const fs::path& dir, const std::string& extra)
{
	std::ifstream in(kSrc + "/config/skidloc.yaml");
	std::ofstream out(dir / "c.yaml");
	for (std::string line; std::getline(in, line);)
		out << (line.rfind("robot:", 0) == 0 ? "robot: " + kSrc + "/config/robot.yaml" : line)
		    << "\n";
	out << extra;
	return dir / "c.yaml";
}

json withoutMachine(json s)
{
	for (const char* k : {"wall_time", "realtime_factor", "config", "rawlog"}) s.erase(k);
	if (s.contains("mapping"))
		for (const char* k : {"insertion_seconds", "points_per_second"}) s["mapping"].erase(k);
	return s;
}
}  // namespace

TEST(Run, ARawlogSourceIsReplayByteForByte)
{
	const auto dir = freshDir("run_rawlog");
	// The path relative to the config's folder, as robot: is.
	fs::copy_file(kSrc + "/rawlogs/circle_sand.rawlog", dir / "x.rawlog");
	const auto cfg = configWith(
	    dir, "source:\n  class_name: skidloc::RawlogSource\n  params: {path: x.rawlog}\n");
	const auto r = run(kExe + " run --quiet --config " + quote(cfg.string()) + " --out " +
	                   quote((dir / "run").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	ASSERT_EQ(run(kExe + " replay --quiet --rawlog " + quote((dir / "x.rawlog").string()) +
	              " --out " + quote((dir / "replay").string()))
	              .exit_code,
	          0);
	std::size_t files = 0;
	for (const auto& f : fs::directory_iterator(dir / "replay"))
	{
		const auto name = f.path().filename().string();
		++files;
		if (name == "summary.json") continue;
		EXPECT_TRUE(slurp(f.path()) == slurp(dir / "run" / name)) << name;
	}
	EXPECT_GE(files, 7u);  // trajectory, states, estimates, alerts, the three map files, summary
	const auto s = json::parse(slurp(dir / "run" / "summary.json"));
	EXPECT_EQ(s["rawlog"], (dir / "x.rawlog").string());
	EXPECT_EQ(withoutMachine(s),
	          withoutMachine(json::parse(slurp(dir / "replay" / "summary.json"))));
}

TEST(Run, TheSourceIsCheckedLikeAStage)
{
	const auto dir = freshDir("run_errors");
	const auto attempt =
	    [&](const std::string& name, const std::string& source, bool names_config = true)
	{
		const auto sub = dir / name;
		fs::create_directories(sub);
		const auto r =
		    run(kExe + " run --quiet --config " + quote(configWith(sub, source).string()) +
		        " --out " + quote((sub / "out").string()));
		EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
		EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << name << ": one line: " << r.err;
		if (names_config)
		{
			EXPECT_NE(r.err.find((sub / "c.yaml").string()), std::string::npos) << r.err;
		}
		return r.err;
	};
	EXPECT_NE(attempt("none", "").find("key 'source': missing"), std::string::npos);
	const auto unknown = attempt("unknown", "source: {class_name: acme::Nope}\n");
	EXPECT_NE(unknown.find("key 'source.class_name': 'acme::Nope' is not a registered source"),
	          std::string::npos)
	    << unknown;
	EXPECT_NE(unknown.find("skidloc::RawlogSource"), std::string::npos) << unknown;
	EXPECT_NE(unknown.find("skidloc::DdsSource"), std::string::npos) << unknown;
	const auto key = attempt("key",
	                         "source: {class_name: skidloc::RawlogSource, params: "
	                         "{path: x.rawlog, speed: 2}}\n");
	EXPECT_NE(key.find("source.params.speed"), std::string::npos) << key;
	// The input's own error: the file, found relative to the config's folder.
	const auto missing = attempt("missing",
	                             "source: {class_name: skidloc::RawlogSource, params: {path: "
	                             "nothere.rawlog}}\n",
	                             false);
	EXPECT_NE(
	    missing.find((dir / "missing" / "nothere.rawlog").string() + ": rawlog file not found"),
	    std::string::npos)
	    << missing;
	const auto stage = attempt("stage", "source: {class_name: skidloc::AlertFileStage}\n");
	EXPECT_NE(stage.find("is not a concrete skidloc::ConfigurableSource"), std::string::npos)
	    << stage;
}
