#pragma once
// What `skidloc replay` sees of a rawlog: every object through the pipeline's
// ObservationAdapter, as the estimator's samples.

#include <skidloc/io/rawlog_reader.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/pipeline/observation_adapter.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationPointCloud.h>

#include <string>
#include <vector>

namespace skidloc::test
{
struct ReplayView
{
	std::vector<estimation::ImuSample> imu;
	std::vector<estimation::WheelSpeedSample> wheels;
	std::vector<mrpt::obs::CObservationPointCloud::Ptr> clouds;
};

inline ReplayView replayView(const std::string& rawlog, const io::RobotConfig& robot)
{
	ReplayView v;
	pipeline::ObservationAdapter adapter(robot, {});
	io::RawlogReader reader(rawlog);
	const auto take = [&](const std::optional<pipeline::Sample>& s)
	{
		if (!s) return;
		if (const auto* i = std::get_if<estimation::ImuSample>(&*s)) v.imu.push_back(*i);
		if (const auto* w = std::get_if<estimation::WheelSpeedSample>(&*s)) v.wheels.push_back(*w);
	};
	while (auto obj = reader.next())
	{
		if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj))
			for (const auto& a : *acts) take(adapter.fromAction(*a));
		else if (auto c = std::dynamic_pointer_cast<mrpt::obs::CObservationPointCloud>(obj))
			v.clouds.push_back(c);
		else if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
			take(adapter.fromObservation(*o));
	}
	return v;
}
}  // namespace skidloc::test
