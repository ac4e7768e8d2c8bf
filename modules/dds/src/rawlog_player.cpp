#include <skidloc/dds/rawlog_player.h>
#include <skidloc/io/rawlog_items.h>
#include <skidloc/io/rawlog_reader.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace skidloc::dds
{
namespace
{
using Clock = std::chrono::steady_clock;

bool sleepUntil(const std::atomic<bool>& stop, Clock::time_point t)
{
	while (Clock::now() < t)
	{
		if (stop.load()) return false;
		std::this_thread::sleep_for(
		    std::min<Clock::duration>(t - Clock::now(), std::chrono::milliseconds(20)));
	}
	return !stop.load();
}
}  // namespace

bool playRawlog(SensorPublisher& pub, const std::string& rawlog, const PlayOptions& opt,
                const std::atomic<bool>& stop)
{
	std::ofstream sent;
	if (!opt.sent_log.empty())
	{
		sent.open(opt.sent_log);
		if (!sent) throw std::runtime_error("cannot write '" + opt.sent_log + "'");
		sent << "stamp,sent_ns\n";
	}
	io::RawlogReader reader(rawlog);
	std::optional<double> first;
	const auto t0 = Clock::now();
	std::size_t skipped_before = 0;
	bool stopped = false;
	const auto publishAt = [&](double t, auto&& publish)
	{
		if (!first) first = t;
		if (t < *first + opt.from) return ++skipped_before, true;
		if (opt.rate > 0 && !sleepUntil(stop, t0 + std::chrono::duration_cast<Clock::duration>(
		                                               std::chrono::duration<double>(
		                                                   (t - *first - opt.from) / opt.rate))))
			return false;
		long long ns = 0;
		if (publish(&ns) && sent) sent << std::fixed << t << ',' << ns << '\n';
		return true;
	};
	// Samples of one instant go out wheel data first, then the IMU (io::sameTimeRank): the
	// order replay's time orderer gives them, so that a live estimator sees the same sequence.
	struct Pending
	{
		double t;
		int rank;  ///< io::sameTimeRank: wheel data, IMU, other
		mrpt::serialization::CSerializable::Ptr obj;
	};
	std::vector<Pending> group;
	const auto flushGroup = [&]()
	{
		std::stable_sort(group.begin(), group.end(),
		                 [](const Pending& x, const Pending& y) { return x.rank < y.rank; });
		for (const auto& p : group)
		{
			if (stopped) break;
			const bool ok =
			    publishAt(p.t,
			              [&](long long* ns)
			              {
				              if (auto act = std::dynamic_pointer_cast<mrpt::obs::CAction>(p.obj))
					              return pub.publish(*act, ns);
				              return pub.publish(
				                  *std::static_pointer_cast<mrpt::obs::CObservation>(p.obj), ns);
			              });
			if (!ok) stopped = true;
		}
		group.clear();
	};
	const auto add = [&](double t, int rank, const mrpt::serialization::CSerializable::Ptr& o)
	{
		if (!group.empty() && t != group.front().t) flushGroup();
		group.push_back({t, rank, o});
	};
	while (!stopped)
	{
		auto obj = reader.next();
		if (!obj) break;
		io::forEachItem(
		    obj,
		    [&](const mrpt::obs::CObservation::Ptr& o)
		    { add(mrpt::Clock::toDouble(o->timestamp), io::sameTimeRank(*o), o); },
		    [&](const auto& act)
		    { add(mrpt::Clock::toDouble(act->timestamp), io::kWheelRank, act.get_ptr()); });
		if (stop.load()) stopped = true;
	}
	if (!stopped) flushGroup();
	return stopped;
}
}  // namespace skidloc::dds
