#include <skidloc/pipeline/progress.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace skidloc::pipeline
{
Progress::Progress(bool enabled, std::string what)
    : enabled_(enabled && ::isatty(STDERR_FILENO)),
      what_(std::move(what)),
      last_(std::chrono::steady_clock::now())
{
}

void Progress::update(std::size_t objects, double data_time)
{
	if (!enabled_) return;
	if (first_data_time_ < 0 && std::isfinite(data_time)) first_data_time_ = data_time;
	const auto now = std::chrono::steady_clock::now();
	if (now - last_ < std::chrono::milliseconds(250)) return;
	last_ = now;
	const double t =
	    std::isfinite(data_time) && first_data_time_ >= 0 ? data_time - first_data_time_ : 0;
	std::fprintf(stderr, "\r[%s] %zu objects, %.1f s of data   ", what_.c_str(), objects, t);
	std::fflush(stderr);
	printed_ = true;
}

void Progress::done()
{
	if (printed_) std::fprintf(stderr, "\n");
	printed_ = false;
}

}  // namespace skidloc::pipeline
