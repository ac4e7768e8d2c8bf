#include "test_utils.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace skidloc::test
{
namespace
{
/** The folders freshDir() made in this process, removed when it exits if every test passed
 *  (a failed test's are kept to look at; SKIDLOC_KEEP_TEST_DIRS=1 keeps them all). A full
 *  test run had left gigabytes in /tmp. Created on the first freshDir() call, inside a test,
 *  so destroyed before GoogleTest's UnitTest singleton. */
class MadeDirs
{
public:
	void add(const std::filesystem::path& d)
	{
		std::lock_guard<std::mutex> lock(mutex_);
		dirs_.insert(d);  // run() reuses one folder per process
	}
	~MadeDirs()
	{
		const char* keep = std::getenv("SKIDLOC_KEEP_TEST_DIRS");
		if ((keep && *keep && std::string(keep) != "0") ||
		    !::testing::UnitTest::GetInstance()->Passed())
			return;
		std::error_code ec;
		for (const auto& d : dirs_) std::filesystem::remove_all(d, ec);
	}

private:
	std::mutex mutex_;
	std::set<std::filesystem::path> dirs_;
};

MadeDirs& madeDirs()
{
	static MadeDirs m;
	return m;
}
}  // namespace

double timeScale()
{
	const char* v = std::getenv("SKIDLOC_TEST_TIME_SCALE");
	if (!v || !*v) return 1.0;
	char* end = nullptr;
	const double s = std::strtod(v, &end);
	if (*end || !(s >= 1.0))
		throw std::runtime_error(std::string("SKIDLOC_TEST_TIME_SCALE: not a number >= 1: '") + v +
		                         "'");
	return s;
}

std::string scaledSeconds(double seconds)
{
	std::ostringstream o;
	o << seconds * timeScale();
	return o.str();
}

std::filesystem::path freshDir(const std::string& name)
{
	const auto d = std::filesystem::temp_directory_path() /
	               ("skidloc_test_" + std::to_string(::getpid()) + "_" + name);
	std::filesystem::remove_all(d);
	std::filesystem::create_directories(d);
	madeDirs().add(d);
	return d;
}

CommandResult run(const std::string& cmd)
{
	CommandResult r;
	const auto errfile = freshDir("cmd_err") / "stderr.txt";
	FILE* p = ::popen((cmd + " 2>" + quote(errfile.string())).c_str(), "r");
	if (!p) return r;
	char buf[4096];
	std::size_t n;
	while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) r.output.append(buf, n);
	const int status = ::pclose(p);
	r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
	r.err = slurp(errfile);
	r.output += r.err;
	return r;
}

void writeRawlog(const std::string& path,
                 const std::vector<mrpt::serialization::CSerializable::Ptr>& objs, bool gzip)
{
	if (gzip)
	{
		mrpt::io::CFileGZOutputStream f(path);
		auto a = mrpt::serialization::archiveFrom(f);
		for (const auto& o : objs) a << *o;
	}
	else
	{
		mrpt::io::CFileOutputStream f(path);
		auto a = mrpt::serialization::archiveFrom(f);
		for (const auto& o : objs) a << *o;
	}
}

std::string slurp(const std::filesystem::path& p)
{
	std::ifstream f(p, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

std::string quote(const std::string& s)
{
	std::string q = "'";
	for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

double ateRmse(const std::string& exe, const std::string& gt, const std::filesystem::path& est)
{
	const auto r =
	    run(quote(exe) + " eval --json --gt " + quote(gt) + " --est " + quote(est.string()));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	const auto j = nlohmann::json::parse(r.output.substr(0, r.output.rfind('}') + 1));
	return j["estimates"][0]["ate"]["rmse"].get<double>();
}

}  // namespace skidloc::test
