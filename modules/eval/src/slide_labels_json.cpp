// X.slides.json as `skidloc label-slides` writes it: the simulator's format (intervals) and
// what the labels were made with (slide_labeller.h).

#include <skidloc/eval/slide_labeller.h>

#include <cmath>

namespace skidloc::eval
{
nlohmann::ordered_json SlideLabels::toJson(const SlideLabelOptions& o) const
{
	nlohmann::ordered_json j;
	j["source"] = "skidloc label-slides";
	j["criterion"] =
	    "body-frame lateral velocity at G from the reference beyond -S_hat(gamma) yaw_rate (eq. 3, "
	    "8-10) by more than the margin, for min_duration, while moving";
	j["parameters"] = {{"smoothing", o.smoothing},
	                   {"margin", o.margin},
	                   {"noise_factor", o.noise_factor},
	                   {"min_duration", o.min_duration},
	                   {"merge_gap", o.merge_gap},
	                   {"min_speed", o.min_speed},
	                   {"max_gap", o.max_gap},
	                   {"max_speed", o.max_speed},
	                   {"max_jump", o.max_jump},
	                   {"fit_kinematics", o.fit_kinematics},
	                   {"max_time_offset", o.max_time_offset}};
	j["kinematics"] = {{"source", model.source},
	                   {"S_hat_0", model(0.0)},
	                   {"S_hat_1", model(1.0)},
	                   {"constant", std::isfinite(model.constant_s)}};
	j["reference_noise_std"] = noise_std;
	j["margin_used"] = margin_used;
	j["yaw_rate_slope"] = yaw_rate_slope;
	j["time_offset"] = time_offset;
	j["time_offset_correlation"] = std::isfinite(time_offset_correlation)
	                                   ? nlohmann::ordered_json(time_offset_correlation)
	                                   : nlohmann::ordered_json(nullptr);
	j["time_offset_source"] = time_offset_source;
	j["merge_gap"] = o.merge_gap;
	j["intervals"] = nlohmann::ordered_json::array();
	for (const auto& s : slides)
		j["intervals"].push_back(
		    {{"start", s.start}, {"end", s.end}, {"duration", s.end - s.start}});
	j["sliding_time"] = sliding_time;
	j["labelled_time"] = labelled_time;
	j["skipped"] = nlohmann::ordered_json::array();
	for (const auto& s : skipped)
		j["skipped"].push_back({{"start", s.start}, {"end", s.end}, {"reason", s.cause}});
	j["skipped_time"] = skipped_time;
	j["reference_gaps"] = gaps;
	j["reference_jumps"] = jumps;
	return j;
}

}  // namespace skidloc::eval
