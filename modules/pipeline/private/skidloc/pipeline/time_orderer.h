#pragma once
// Puts samples from several sensors back into time order: samples are held for a short
// window and released oldest first, so an IMU sample that arrives after a later wheel reading
// (different rates, different latencies) is still processed in its place. A sample older than
// what was already released is late: it is dropped and counted (replay), or passed on at once
// and counted (live, where the window is kept short for latency and a wheel reading a few
// milliseconds late is still the newest one the estimator has).

#include <skidloc/pipeline/observation_adapter.h>

#include <functional>
#include <queue>
#include <vector>

namespace skidloc::pipeline
{
class TimeOrderer
{
public:
	/** `start_window_s`: until both wheel and IMU samples have been seen, samples are held
	 *  within this window instead (live mode: the first samples of two topics may arrive in
	 *  any order, and the estimator's start must not depend on it). */
	explicit TimeOrderer(double window_s, bool pass_late = false, double start_window_s = -1)
	    : window_(window_s), pass_late_(pass_late), start_window_(start_window_s)
	{
	}

	/** Adds a sample; calls `out` for every sample that is now older than the newest minus
	 *  the window. */
	void push(const Sample& s, const std::function<void(const Sample&)>& out);
	/** Releases everything still held. */
	void flush(const std::function<void(const Sample&)>& out);

	std::size_t late() const { return late_; }               ///< dropped
	std::size_t passedLate() const { return passed_late_; }  ///< passed on out of order

private:
	struct Item
	{
		double t;
		int rank;  ///< io::sameTimeRank: at equal times wheel data goes before the IMU step using
		           ///< it
		std::size_t seq;  ///< then arrival order
		Sample s;
		bool operator>(const Item& o) const
		{
			if (t != o.t) return t > o.t;
			if (rank != o.rank) return rank > o.rank;
			return seq > o.seq;
		}
	};
	double window_;
	bool pass_late_;
	double start_window_;
	bool seen_[2] = {false, false};  ///< wheel (rank 0), IMU (rank 1) samples seen
	std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q_;
	double newest_ = -1e300, released_ = -1e300;
	std::size_t seq_ = 0, late_ = 0, passed_late_ = 0;
};

/** The time of a sample. */
double sampleTime(const Sample& s);

}  // namespace skidloc::pipeline
