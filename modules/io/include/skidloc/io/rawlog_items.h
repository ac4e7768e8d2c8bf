#pragma once
// What one rawlog object holds, item by item: the one walk over rawlog objects that replay, the
// MRPT-odometry writer and `play` share, and the one rule for ordering the items of one instant.
// A rawlog is either observations alone, or action collections and sensory frames in turn;
// both come down to observations and actions here.

#include <skidloc/io/class_cast.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CSerializable.h>

#include <memory>

namespace skidloc::io
{
/** Calls `on_observation(const CObservation::Ptr&)` for each observation of a sensory frame
 *  (as stored, null entries included) or for an observation itself, and
 *  `on_action(const auto& action)` for each action of an action collection (the collection's
 *  element: `*a` is the CAction, `a.get_ptr()` its pointer). Returns false when `obj` is
 *  none of the three (the caller counts it). */
template <class OnObservation, class OnAction>
bool forEachItem(const std::shared_ptr<mrpt::serialization::CSerializable>& obj,
                 OnObservation&& on_observation, OnAction&& on_action)
{
	if (auto sf = classPointerCast<mrpt::obs::CSensoryFrame>(obj))
	{
		for (const auto& o : *sf) on_observation(o);
		return true;
	}
	if (auto acts = classPointerCast<mrpt::obs::CActionCollection>(obj))
	{
		for (const auto& a : *acts) on_action(a);
		return true;
	}
	if (auto o = classPointerCast<mrpt::obs::CObservation>(obj))
	{
		on_observation(o);
		return true;
	}
	return false;
}

/** Items of one instant are taken in this order, whatever order they were stored in: wheel
 *  data (odometry, actions) first, then the IMU whose step uses it, then the rest (the
 *  estimator's time orderer, and `play`, which sends them so that a live run sees replay's
 *  sequence). */
enum SameTimeRank : int
{
	kWheelRank = 0,
	kImuRank = 1,
	kOtherRank = 2
};
inline int sameTimeRank(const mrpt::obs::CObservation& o)
{
	if (isA<mrpt::obs::CObservationIMU>(o)) return kImuRank;
	if (isA<mrpt::obs::CObservationOdometry>(o)) return kWheelRank;
	return kOtherRank;
}
}  // namespace skidloc::io
