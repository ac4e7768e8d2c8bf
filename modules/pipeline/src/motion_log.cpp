#include <skidloc/io/class_cast.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/pipeline/motion_log.h>
#include <skidloc/pipeline/observation_adapter.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CSensoryFrame.h>

namespace skidloc::pipeline
{
MotionLog readMotionLog(const std::string& rawlog, const io::RobotConfig& robot)
{
	MotionLog log;
	ObservationAdapter adapter(robot, {});
	io::RawlogReader reader(rawlog);
	const auto take = [&](const std::optional<Sample>& s)
	{
		if (!s) return;
		if (const auto* i = std::get_if<estimation::ImuSample>(&*s)) log.imu.push_back(*i);
		if (const auto* w = std::get_if<estimation::WheelSpeedSample>(&*s))
			log.wheels.push_back(*w);
	};
	const auto observation = [&](const mrpt::obs::CObservation::Ptr& o)
	{
		if (io::classPointerCast<mrpt::obs::CObservationPointCloud>(o)) ++log.point_clouds;
		take(adapter.fromObservation(*o));
	};
	while (auto obj = reader.next())
	{
		if (auto acts = io::classPointerCast<mrpt::obs::CActionCollection>(obj))
			for (const auto& a : *acts) take(adapter.fromAction(*a));
		else if (auto sf = io::classPointerCast<mrpt::obs::CSensoryFrame>(obj))
			for (const auto& o : *sf) observation(o);
		else if (auto o = io::classPointerCast<mrpt::obs::CObservation>(obj))
			observation(o);
	}
	return log;
}

}  // namespace skidloc::pipeline
