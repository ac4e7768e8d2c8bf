#pragma once
// `skidloc play`: a rawlog's IMU and wheel data out through a SensorPublisher, paced to the
// data's time. Samples of one instant go out wheel data first, then the IMU: the order
// replay's time orderer gives them, so that a live estimator sees replay's sequence.

#include <skidloc/dds/sensor_io.h>

#include <atomic>
#include <string>

namespace skidloc::dds
{
struct PlayOptions
{
	double rate = 1.0;     ///< 1: real time, 2: twice as fast, 0: as fast as possible
	double from = 0.0;     ///< start this far into the data [s]
	std::string sent_log;  ///< CSV of each sample's stamp and monotonic send time [ns] ("": none)
};

/** Publishes the rawlog until its end or `stop`; returns true if stopped early. Throws the
 *  reader's errors (naming the file and object) and std::runtime_error for an unwritable
 *  sent_log. */
bool playRawlog(SensorPublisher& pub, const std::string& rawlog, const PlayOptions& o,
                const std::atomic<bool>& stop);
}  // namespace skidloc::dds
