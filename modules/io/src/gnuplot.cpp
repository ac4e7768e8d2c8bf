#include <skidloc/io/gnuplot.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace skidloc::io
{
std::string gnuplotQuote(const std::string& path)
{
	std::string q = "'";
	for (char c : path) q += c == '\'' ? std::string("''") : std::string(1, c);
	return q + "'";
}

void runGnuplot(const std::string& script)
{
	const auto file = std::filesystem::temp_directory_path() /
	                  ("skidloc_plot_" + std::to_string(::getpid()) + ".gp");
	std::ofstream(file) << script;
	const std::string cmd = "gnuplot " + file.string() + " 2>&1";
	FILE* p = ::popen(cmd.c_str(), "r");
	if (!p) throw std::runtime_error("cannot run gnuplot");
	std::string output;
	char buf[512];
	while (std::fgets(buf, sizeof(buf), p)) output += buf;
	const int status = ::pclose(p);
	std::filesystem::remove(file);
	if (!WIFEXITED(status) || WEXITSTATUS(status) == 127)
		throw std::runtime_error("gnuplot not found: install the Debian package gnuplot-nox");
	if (WEXITSTATUS(status) != 0)
		throw std::runtime_error("gnuplot failed: " + output.substr(0, output.find('\n')));
}

void runGnuplot(const std::string& script, const std::string& data)
{
	struct Remove
	{
		const std::string& f;
		~Remove() { std::filesystem::remove(f); }
	} remove{data};
	runGnuplot(script);
}
}  // namespace skidloc::io
