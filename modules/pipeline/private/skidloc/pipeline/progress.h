#pragma once
// A throttled one-line progress report on stderr, only when stderr is a terminal.

#include <chrono>
#include <string>

namespace skidloc::pipeline
{
class Progress
{
public:
	/** `enabled` is further restricted to stderr being a terminal. */
	Progress(bool enabled, std::string what);
	void update(std::size_t objects, double data_time);
	void done();

private:
	bool enabled_;
	std::string what_;
	std::chrono::steady_clock::time_point last_;
	double first_data_time_ = -1;
	bool printed_ = false;
};

}  // namespace skidloc::pipeline
