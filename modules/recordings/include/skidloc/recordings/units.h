#pragma once
// Raw values as recorded → skidloc's units and frames (recording.h), for every reader alike.

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

namespace skidloc::recordings
{
/** Gyro and accelerometer values as recorded → ω_B [rad/s], A_B [m/s²] in FLU. */
ImuRecord imuRecord(double t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
                    const ImportOptions& o);

/** What a wheel unit measures. */
WheelQuantity quantityOf(WheelUnit u);

/** One side's value as recorded → rad/s, rad or ticks (quantityOf), signs applied. */
double wheelValue(double raw, bool left, const ImportOptions& o);

/** A reference pose in `o.reference_frame` → a body pose with z up: an FRD body in an NED
 *  world becomes an FLU body in the world with x north, y west, z up (both rotated by π
 *  about x). */
io::StampedPose referencePose(const io::StampedPose& p, const ImportOptions& o);

}  // namespace skidloc::recordings
