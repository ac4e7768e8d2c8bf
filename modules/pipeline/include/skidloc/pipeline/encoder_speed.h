#pragma once
// Wheel speeds from absolute encoder tick counts, robust to encoders coarser than robot.yaml
// says. A speed taken over one reading interval carries the counts' rounding: each count is
// off by up to one encoder step q, so the difference of two is off by a triangular error of
// σ = q/√6 and the rim speed over an interval T by r·q·(2π/ticks_per_rev)/(√6·T). With
// robot.yaml's 19150 ticks per revolution that is 0.7 mm/s over one 20 ms reading; with a
// 500-line encoder whose firmware reports in those ticks (steps of 38.3) it is 2.8 cm/s, per
// side and per reading, which the filter takes for slip and the slide monitor for slides.
//
// The class watches the counts' steps. The second difference of a wheel's counts over equal
// intervals, E = |Δ_{k+1} − 2Δ_k + Δ_{k−1}|, removes the speed and a constant acceleration:
// on an encoder that resolves one tick it is 0..4 (rounding) with a rare larger value
// (jerk); on one that moves in steps of q ticks it is 0..4 or within 4 of q or 2q, and the
// values 5..q−5 never occur. When the smallest E of at least 5 is kMinJump or more and
// recurs (kMinCluster times within 8 of it), q is the mean of that cluster. The speed is then
// taken over the shortest window back in time whose rounding error stays within
// `quantisation_std` (at most `max_window`); otherwise over the last interval, as before.
// docs/equations.md, "Wheel speeds from coarse encoders".

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skidloc::pipeline
{
class EncoderSpeed
{
public:
	struct Parameters
	{
		/** The counts' rounding may add at most this σ to a rim speed [m/s], > 0. */
		double quantisation_std = 0.005;
		/** The longest window a speed is differentiated over [s], > 0. */
		double max_window = 0.25;
	};
	/** One absolute reading (CObservationOdometry's encoder ticks). */
	struct Reading
	{
		double t = 0;  ///< [s]
		int32_t ticks_l = 0, ticks_r = 0;
	};

	/** `ticks_per_rev`, `wheel_radius` [m]: robot.yaml's. */
	EncoderSpeed(long ticks_per_rev, double wheel_radius, const Parameters& p);

	/** Feeds a reading, newer than the previous one (an older or equal time replaces the
	 *  readings it does not follow; the previous reading again is ignored). */
	void add(const Reading& r);
	/** The reading the speed at the newest one is differentiated from: the previous one, or
	 *  further back on a coarse encoder. Nothing before the second reading. */
	const Reading* from() const;

	/** ω_L, ω_R [rad/s] at the newest reading, from from() (int32 wrap-around handled by
	 *  the unsigned difference). Nothing before the second reading. */
	std::optional<std::pair<double, double>> speeds() const;
	/** ω_L, ω_R [rad/s] over (a.t, b.t]. */
	std::pair<double, double> speedsBetween(const Reading& a, const Reading& b) const;

	/** The encoder's step in robot.yaml's ticks: 1 until a coarser one is detected. */
	double step() const { return step_; }
	/** The window a speed is currently taken over [s] (0: the last interval). */
	double window() const { return window_; }
	/** Readings whose speed was taken over more than the last interval so far. */
	std::size_t windowedReadings() const { return windowed_; }
	/** Whether the counts were found to move in steps of more than a tick. */
	bool coarse() const { return step_ > 1.0; }
	/** A one-line warning when coarse(), naming the step, robot.yaml's ticks and the window. */
	std::optional<std::string> warning() const;

	/** The smallest E that counts as a step [ticks]: steps of about 12 ticks and more are
	 *  detected (smaller ones overlap the rounding of the counts themselves). */
	static constexpr int kMinJump = 8;
	static constexpr std::size_t kMinCluster = 20;  ///< E values near the step it needs
	/** ... and this share of the E computed while the wheel turns: a coarse encoder's steps
	 *  show on 16-42 % of the readings (speeds of 1.6-8 rad/s), a planner's acceleration
	 *  corners on a few. Asked until the step is found, not after (a steady speed that
	 *  seldom crosses a step lowers the share, not the resolution). */
	static constexpr double kMinShare = 0.1;
	/** Times closer than this are equal [s] (an epoch time in a double resolves 0.24 µs). */
	static constexpr double kTimeTolerance = 1e-6;

	/** The rounding σ of a rim speed over `window` [s] with steps of `step` ticks [m/s]. */
	double roundingStd(double step, double window) const;

private:
	void learnStep(int64_t delta_l, int64_t delta_r, double dt);
	void chooseWindow();
	void findStep();

	long ticks_per_rev_;
	double wheel_radius_;
	Parameters p_;
	/** The readings of the last max_window, oldest first: a ring that grows to the
	 *  working size once, so that the per-reading path does not allocate (a deque would, a
	 *  block every 32 readings). */
	class History
	{
	public:
		bool empty() const { return size_ == 0; }
		std::size_t size() const { return size_; }
		const Reading& operator[](std::size_t i) const { return buf_[(head_ + i) % buf_.size()]; }
		const Reading& front() const { return (*this)[0]; }
		const Reading& back() const { return (*this)[size_ - 1]; }
		void push_back(const Reading& r);
		void pop_back() { --size_; }
		void pop_front() { head_ = (head_ + 1) % buf_.size(), --size_; }

	private:
		std::vector<Reading> buf_;
		std::size_t head_ = 0, size_ = 0;
	};
	History history_;
	double rad_per_tick_;  ///< 2π / ticks_per_rev
	struct Wheel
	{
		std::optional<int64_t> delta, change;  ///< the last increment and its change [ticks]
	};
	Wheel left_, right_;
	double last_dt_ = 0;
	/** Counts of E for E in [5, kBins). */
	static constexpr int kBins = 4096;
	std::array<uint32_t, kBins> jumps_{};
	int smallest_jump_ = kBins, largest_jump_ = 0;  ///< the smallest and largest E ≥ 5 seen
	bool jumps_changed_ = false;
	static constexpr int kStepEvery = 25;
	int since_step_ = 0;        ///< readings since the step was last found
	std::size_t compared_ = 0;  ///< E values computed while the wheel turned
	std::size_t windowed_ = 0;
	double step_ = 1.0, window_ = 0.0;
	double interval_ = 0.0;  ///< the last reading interval [s]
};

}  // namespace skidloc::pipeline
