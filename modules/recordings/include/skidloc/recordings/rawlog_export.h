#pragma once
// A recording as an MRPT rawlog, the one input skidloc's replay, calibrate and play read:
//   - each IMU record → CObservationIMU ("imu", angular rates and specific force);
//   - each wheel record but the first → a CActionCollection holding a
//     skidloc::CActionSkidSteerMovement over the interval since the one before: the recorded
//     speeds as they are (no synthetic encoder ticks); from angles or ticks, their mean speed
//     over the interval (ticks are kept in the action, so a coarse encoder's speeds can be
//     taken over a longer window by the pipeline);
//   - each point cloud → CObservationPointCloud;
// in time order (a wheel record before an IMU record of the same time, as replay orders
// them), and the reference as `X.gt.tum`. Both files appear complete or not at all.

#include <skidloc/kinematics/skid_steer_motion.h>
#include <skidloc/recordings/recording.h>

#include <string>

namespace skidloc::recordings
{
struct RawlogExport
{
	std::string rawlog;     ///< X.rawlog
	std::string reference;  ///< X.gt.tum ("" or no reference: not written)
	/** The motion model's geometry stored in each action (for MRPT's apps). */
	kinematics::SkidSteerGeometry geometry;
	bool gzip = true;
};

struct ExportCounts
{
	std::size_t imu = 0, wheel_actions = 0, clouds = 0, reference = 0;
};

/** Writes the files; throws naming the file when it cannot be written. */
ExportCounts writeRawlog(const Recording& r, const RawlogExport& e);

}  // namespace skidloc::recordings
