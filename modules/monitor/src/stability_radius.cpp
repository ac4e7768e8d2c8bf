// The stability margin's R_min for a robot: eq. (31), or the derived friction-peak boundary.

#include <skidloc/dynamics/stability.h>
#include <skidloc/dynamics/steady_turn.h>
#include <skidloc/monitor/slide_monitor.h>

#include <memory>

namespace skidloc::monitor
{
SlideMonitor::MinStableRadius SlideMonitor::minStableRadiusFor(const io::RobotConfig& r,
                                                               const Parameters& p)
{
	if (p.stability_model == "derived")
	{
		auto b = std::make_shared<dynamics::DerivedStabilityBoundary>(
		    r.dynamicsParams(), dynamics::builtinMaterials().at(p.stability_terrain));
		return [b](double wl, double wr) { return (*b)(wl, wr); };
	}
	const double r_min = dynamics::minStableTurningRadius(
	    {r.wheel_radius, r.track_width, r.wheelbase, r.mass, r.yaw_inertia});  // eq. (31)
	return [r_min](double, double) { return r_min; };
}
}  // namespace skidloc::monitor
