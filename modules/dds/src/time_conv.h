#pragma once
// Internal: MRPT timestamps (100 ns since 1601) ↔ builtin_interfaces/Time (since 1970), exact.

#include <builtin_interfaces.h>

#include <mrpt/core/Clock.h>

#include <cstdint>

namespace skidloc::dds
{
inline std::int64_t unixEpochTicks()
{
	static const std::int64_t e = mrpt::Clock::fromDouble(0.0).time_since_epoch().count();
	return e;
}

inline void toTime(const mrpt::Clock::time_point& tp, builtin_interfaces::msg::dds_::Time_& out)
{
	const std::int64_t u = tp.time_since_epoch().count() - unixEpochTicks();  // 100 ns
	std::int64_t sec = u / 10000000;
	std::int64_t rem = u % 10000000;
	if (rem < 0) rem += 10000000, --sec;
	out.sec(static_cast<std::int32_t>(sec));
	out.nanosec(static_cast<std::uint32_t>(rem * 100));
}

inline mrpt::Clock::time_point toMrpt(const builtin_interfaces::msg::dds_::Time_& t)
{
	return mrpt::Clock::time_point(mrpt::Clock::duration(
	    unixEpochTicks() + std::int64_t(t.sec()) * 10000000 + std::int64_t(t.nanosec() / 100)));
}
}  // namespace skidloc::dds
