// The one place that registers libskidloc_mrpt's classes with mrpt-rtti.

#include <skidloc/estimation/estimator.h>
#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/estimation/wheel_odometry.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/core/initializer.h>
#include <mrpt/maps/registerAllClasses.h>
#include <mrpt/obs/registerAllClasses.h>
#include <mrpt/rtti/CObject.h>

namespace
{
void registerOwnClasses()
{
	using namespace skidloc;
	mrpt::rtti::registerClass(CLASS_ID(CActionSkidSteerMovement));
	mrpt::rtti::registerClass(CLASS_ID(CObservationSkidSteerState));
	mrpt::rtti::registerClass(CLASS_ID(Estimator));
	mrpt::rtti::registerClass(CLASS_ID(WheelOdometry));
	mrpt::rtti::registerClass(CLASS_ID(SlipAwareEKF));
	mrpt::rtti::registerClass(CLASS_ID(ImuStrapdown));
	mrpt::rtti::registerClass(CLASS_ID(ConventionalEKF));
}
}  // namespace

// Runs when the library is loaded, by a program linking it or by dlopen (--plugins).
MRPT_INITIALIZER(registerAllClasses_skidloc_mrpt_at_load)
{
	registerOwnClasses();
}

namespace skidloc
{
void registerAllClasses_skidloc_mrpt()
{
	// Debian links with --as-needed: register MRPT's observation classes explicitly so that
	// reading a rawlog never fails with "class ... not registered".
	mrpt::obs::registerAllClasses_mrpt_obs();
	mrpt::maps::registerAllClasses_mrpt_maps();  // point clouds inside observations
	registerOwnClasses();
}
}  // namespace skidloc
