#include <skidloc/recordings/sample_hold.h>

namespace skidloc::recordings
{
namespace
{
bool same(const ImuRecord& a, const ImuRecord& b)
{
	return a.gyro == b.gyro && a.accel == b.accel;
}
bool same(const WheelRecord& a, const WheelRecord& b)
{
	return a.left == b.left && a.right == b.right;
}
/** Whether more than kHeldShare of the records that `counts` repeat the one before. */
template <class Record, class Counts>
bool repeatsOften(const std::vector<Record>& v, Counts&& counts)
{
	std::size_t repeats = 0, counted = 0;
	for (std::size_t i = 1; i < v.size(); ++i)
		if (counts(v[i])) ++counted, repeats += same(v[i], v[i - 1]);
	return counted > 0 && repeats > kHeldShare * counted;
}

template <class Record>
void dropRepeatsOf(std::vector<Record>& v, StreamStats& st, const ImportOptions& o)
{
	const bool drop = o.repeats == ImportOptions::Repeats::drop ||
	                  (o.repeats == ImportOptions::Repeats::automatic && st.sample_and_hold);
	if (!drop || v.size() < 2) return;
	std::vector<Record> kept;
	kept.reserve(v.size());
	kept.push_back(v.front());
	std::size_t dropped = 0;
	for (std::size_t i = 1; i < v.size(); ++i)
	{
		// A repeat of the last record read (held or not, the value has not changed since).
		if (same(v[i], v[i - 1]) && v[i].t - kept.back().t < o.max_hold)
		{
			++dropped;
			continue;
		}
		kept.push_back(v[i]);
	}
	if (dropped) st.dropped["repeats"] += dropped;
	v = std::move(kept);
}
}  // namespace

void dropRepeats(Recording& r, const ImportOptions& o)
{
	r.imu_stats.sample_and_hold = repeatsOften(r.imu, [](const ImuRecord&) { return true; });
	// Wheel speeds do repeat exactly on their own (a quantised encoder at a steady speed, a
	// standing robot's zeros): they are taken as held when the IMU is (one logger holds every
	// topic) and their moving values repeat too. Repeated angles or ticks are zero speed
	// either way: dropping those a hold repeated only lengthens the interval the next speed is
	// taken over.
	const bool speeds = r.wheel_quantity == WheelQuantity::speed;
	r.wheel_stats.sample_and_hold =
	    r.imu_stats.sample_and_hold &&
	    repeatsOften(r.wheels, [speeds](const WheelRecord& w)
	                 { return !speeds || w.left != 0 || w.right != 0; });
	dropRepeatsOf(r.imu, r.imu_stats, o);
	dropRepeatsOf(r.wheels, r.wheel_stats, o);
}

}  // namespace skidloc::recordings
