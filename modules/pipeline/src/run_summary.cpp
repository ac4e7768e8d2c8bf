#include <skidloc/kinematics/s_model.h>
#include <skidloc/pipeline/run_summary.h>

#include <cmath>

namespace skidloc::pipeline
{
nlohmann::json calibrationSummary(const estimation::EstimatorState& st, const PipelineConfig& c)
{
	const auto& cal = st.calibration;
	const auto m = kinematics::SAnchors{cal.s0, cal.s1}.coefficients(c.robot.s_model.a1);
	nlohmann::json j = {{"s0", cal.s0},
	                    {"s1", cal.s1},
	                    {"s0_std", cal.s0_std},
	                    {"s1_std", cal.s1_std},
	                    {"a1", m.a1},
	                    {"a2", m.a2},
	                    {"a3", m.a3},
	                    {"wheel_scale", cal.wheel_scale},
	                    {"wheel_scale_std", cal.wheel_scale_std},
	                    {"wheel_radius", cal.wheel_scale * c.robot.wheel_radius}};
	if (std::isfinite(cal.effective_track_width))
	{
		j["effective_track_width"] = cal.effective_track_width;
		j["effective_track_width_std"] = cal.effective_track_width_std;
		j["track_multiplier"] = cal.effective_track_width / c.robot.track_width;
	}
	if (std::isfinite(cal.imu_pitch))
	{
		j["imu_pitch_deg"] = cal.imu_pitch * 180 / M_PI;
		j["imu_pitch_std_deg"] = cal.imu_pitch_std * 180 / M_PI;
	}
	return j;
}

}  // namespace skidloc::pipeline
