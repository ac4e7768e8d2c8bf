#pragma once
// Loggers that record the latest message of each topic at their own rate (sample-and-hold)
// write the same message again and again between the sensor's updates, each time with the
// logger's timestamp. Those repeats are not measurements: a filter that takes them as such
// sees a 20 Hz IMU where there is an 8 Hz one, and wheel speeds late by up to a sensor period.
//
// The IMU is found to be held when more than `kHeldShare` of its records repeat the previous
// one exactly: an IMU's six noisy values never do. Wheel speeds repeat on their own (a
// standing robot's zeros, a quantised encoder at a steady speed): they are taken as held when
// the IMU is (one logger holds every topic) and more than kHeldShare of their moving records
// repeat too. A held stream's repeats are dropped, but for one every `max_hold` seconds (a
// constant value still reaches the filter: a standing robot's zero wheel speeds are its
// standstill updates).

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

namespace skidloc::recordings
{
/** Share of repeated records above which a stream is taken as held [-]. */
inline constexpr double kHeldShare = 0.02;

/** Finds held streams (StreamStats::sample_and_hold) and, as `o.repeats` says, drops their
 *  repeats (counted as StreamStats::dropped["repeats"]). */
void dropRepeats(Recording& r, const ImportOptions& o);

}  // namespace skidloc::recordings
