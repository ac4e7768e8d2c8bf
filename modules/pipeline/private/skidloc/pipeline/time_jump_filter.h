#pragma once
// Guards the stream's time against single timestamps far from it: one IMU sample stamped a
// year ahead would otherwise stretch the run (and the estimator's prediction) to a year. A time
// more than max_jump from the newest accepted one is skipped, unless `confirm` such times in a
// row agree with each other: then the stream itself has moved (a pause in the recording).

#include <cstddef>

namespace skidloc::pipeline
{
class TimeJumpFilter
{
public:
	explicit TimeJumpFilter(double max_jump_s, std::size_t confirm = 3)
	    : max_jump_(max_jump_s), confirm_(confirm)
	{
	}
	/** True when `t` [s] continues the stream; false: skip what carries it. */
	bool accept(double t);

private:
	double max_jump_;
	std::size_t confirm_;
	bool started_ = false;
	double newest_ = 0, candidate_ = 0;
	std::size_t agreeing_ = 0;
};
}  // namespace skidloc::pipeline
