// Every output file of `skidloc replay` (and `calibrate`) on the committed rawlogs, compared
// with a manifest of their hashes made before the pipeline was redesigned (issue 17): a
// refactor of the layer that runs the modules must not change a byte of what a run writes.
//
// summary.json is compared without the keys that measure the machine (wall time, insertion
// time, rates) or name the checkout (config's absolute path). The manifest is
// tests/golden/outputs.txt; after a change that is meant to change outputs, regenerate it with
//   SKIDLOC_GOLDEN_UPDATE=1 build/tests/golden_outputs_test
// and say in the commit which outputs changed and why.

#include "../common/test_utils.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

using namespace skidloc::test;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kManifest = kSrc + "/tests/golden/outputs.txt";

struct Case
{
	std::string name;
	std::string command;  ///< after `skidloc`; OUT stands for the case's output folder
};

const std::vector<Case>& cases()
{
	static const std::vector<Case> c = []
	{
		std::vector<Case> v;
		for (const char* r : {"circle_sand", "figure8", "kin_figure8", "kin_strip", "mm_geometry",
		                      "mm_nostill", "random_mixed", "spiral", "straight"})
			v.push_back({r, std::string("replay --rawlog rawlogs/") + r + ".rawlog --out OUT"});
		const std::string f8 = "replay --rawlog rawlogs/figure8.rawlog --out OUT ";
		for (const char* e : {"ConventionalEKF", "ImuStrapdown", "WheelOdometry"})
			v.push_back({std::string("figure8_") + e, f8 + "--no-map --estimator skidloc::" + e});
		v.push_back({"figure8_scheme1", f8 + "--no-map --scheme 1"});
		v.push_back({"figure8_scheme2", f8 + "--no-map --scheme 2"});
		v.push_back({"random_mixed_mrpt_apps",
		             "replay --rawlog rawlogs/random_mixed.rawlog --out OUT --no-map "
		             "--mrpt-odometry OUT/odometry.rawlog --mrpt-simplemap OUT/scans.simplemap"});
		v.push_back({"circle_sand_map_poses",
		             "replay --rawlog rawlogs/circle_sand.rawlog --out OUT "
		             "--map-poses rawlogs/circle_sand.gt.tum"});
		// The other layouts of SlipAwareEKF (9, 15 and 21 states), for refactors of the filter.
		const std::string ks = "replay --rawlog rawlogs/kin_strip.rawlog --out OUT --no-map ";
		v.push_back({"kin_strip_9states", ks + "--config tests/golden/nine_states.yaml"});
		v.push_back({"kin_strip_9states_scheme2",
		             ks + "--config tests/golden/nine_states.yaml --scheme 2"});
		v.push_back({"kin_strip_15states", ks + "--config tests/golden/fifteen_states.yaml"});
		v.push_back({"kin_figure8_imu_pitch",
		             "replay --rawlog rawlogs/kin_figure8.rawlog --out OUT --no-map "
		             "--config tests/golden/imu_pitch.yaml"});
		v.push_back({"figure8_calibrate",
		             "calibrate --rawlog rawlogs/figure8.rawlog --out OUT/robot.yaml"});
		return v;
	}();
	return c;
}

/** FNV-1a, 64 bits: enough to notice that a file changed (this is not about attackers). */
std::uint64_t fnv1a(const std::string& bytes)
{
	std::uint64_t h = 0xcbf29ce484222325ull;
	for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
	return h;
}

/** summary.json without what measures the machine or names the checkout. */
std::string normalisedSummary(const std::string& text)
{
	auto j = nlohmann::json::parse(text);
	for (const char* k : {"wall_time", "realtime_factor", "config"}) j.erase(k);
	if (j.contains("mapping") && j["mapping"].is_object())
		for (const char* k : {"insertion_seconds", "points_per_second"}) j["mapping"].erase(k);
	return j.dump(1);
}

/** "file size hash" per output file of the case, sorted by file. */
std::map<std::string, std::string> fingerprint(const fs::path& out)
{
	std::map<std::string, std::string> m;
	for (const auto& e : fs::recursive_directory_iterator(out))
	{
		if (!e.is_regular_file()) continue;
		const std::string rel = fs::relative(e.path(), out).string();
		std::string bytes = slurp(e.path());
		if (rel == "summary.json") bytes = normalisedSummary(bytes);
		char h[17];
		std::snprintf(h, sizeof h, "%016llx", static_cast<unsigned long long>(fnv1a(bytes)));
		m[rel] = std::to_string(bytes.size()) + " " + h;
	}
	return m;
}

/** The manifest: case → file → "size hash". */
std::map<std::string, std::map<std::string, std::string>> readManifest()
{
	std::map<std::string, std::map<std::string, std::string>> m;
	std::ifstream f(kManifest);
	std::string line;
	while (std::getline(f, line))
	{
		if (line.empty() || line[0] == '#') continue;
		std::istringstream s(line);
		std::string c, file, size, hash;
		s >> c >> file >> size >> hash;
		m[c][file] = size + " " + hash;
	}
	return m;
}

void PrintTo(const Case& c, std::ostream* os)
{
	*os << c.name;
}

class GoldenOutputs : public ::testing::TestWithParam<Case>
{
};

TEST_P(GoldenOutputs, EveryOutputFileIsUnchanged)
{
	const Case& c = GetParam();
	const fs::path out = freshDir("golden_" + c.name);
	std::string cmd = c.command;
	for (std::size_t p; (p = cmd.find("OUT")) != std::string::npos;)
		cmd.replace(p, 3, out.string());
	if (cmd.rfind("replay", 0) == 0) cmd += " --quiet";
	const auto r = run("cd " + quote(kSrc) + " && " + quote(SKIDLOC_EXE) + " " + cmd);
	ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
	const auto got = fingerprint(out);
	ASSERT_FALSE(got.empty()) << cmd;

	if (std::getenv("SKIDLOC_GOLDEN_UPDATE"))
	{
		// One process per case under ctest: each rewrites its own lines of the manifest.
		auto all = readManifest();
		all[c.name] = got;
		std::ofstream f(kManifest + ".tmp");
		f << "# case file size fnv1a64 (tests/integration/golden_outputs_test.cpp)\n";
		for (const auto& [name, files] : all)
			for (const auto& [file, v] : files) f << name << ' ' << file << ' ' << v << '\n';
		f.close();
		fs::rename(kManifest + ".tmp", kManifest);
		GTEST_SKIP() << "manifest updated for " << c.name;
	}
	const auto want = readManifest();
	ASSERT_TRUE(want.count(c.name)) << "no entry for " << c.name << " in " << kManifest;
#ifdef SKIDLOC_SANITIZED
	// Sanitizer builds (-O1, instrumented) vectorise Eigen's reductions differently, so a
	// printed last digit may differ (seen: occupancy.csv's nearest distance 0.1345 against
	// 0.1344). There every case runs for the sanitizers' sake and must write the same files;
	// the bytes are the normal build's to prove.
	const auto names = [](const std::map<std::string, std::string>& m)
	{
		std::vector<std::string> n;
		for (const auto& [k, v] : m) n.push_back(k);
		return n;
	};
	EXPECT_EQ(names(got), names(want.at(c.name))) << cmd;
#else
	EXPECT_EQ(got, want.at(c.name)) << cmd;
#endif
}

INSTANTIATE_TEST_SUITE_P(CommittedRawlogs, GoldenOutputs, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });
}  // namespace
