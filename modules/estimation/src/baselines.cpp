// The baselines built on SlipAwareEKF's machinery.

#include <skidloc/estimation/slip_aware_ekf.h>

IMPLEMENTS_MRPT_OBJECT(ImuStrapdown, skidloc::SlipAwareEKF, skidloc)
IMPLEMENTS_MRPT_OBJECT(ConventionalEKF, skidloc::SlipAwareEKF, skidloc)

namespace skidloc
{
MeasurementSet ConventionalEKF::measurementSet() const
{
	MeasurementSet m;
	m.vz = m.vx = true;  // no-slip wheel speed
	m.vy_zero = true;    // the nonholonomic "no lateral velocity" constraint
	return m;
}
}  // namespace skidloc
