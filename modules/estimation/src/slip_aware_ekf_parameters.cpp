// SlipAwareEKF's parameters: the YAML keys of its `params`, checked (the error names the key),
// the keys that have no effect with each kind of constraints, and the measurements each kind
// makes (MeasurementSet).

#include <skidloc/estimation/slip_aware_ekf.h>

#include <algorithm>

namespace skidloc
{
const std::vector<std::string>& SlipAwareEKF::Parameters::inapplicableKeys(Constraints c)
{
	// no_slip: no scheme, no slide gate (so no slide σ), no S_hat(gamma) in v_By, no standstill
	// updates. none: nor any constraint's σ, what the constraints may correct or the online
	// calibration, which learns from them.
	static const std::vector<std::string> none_of_slip_aware = {"scheme",
	                                                            "gate_raise",
	                                                            "gate_clear",
	                                                            "gate_time",
	                                                            "gate_max_time",
	                                                            "gate_holdoff",
	                                                            "slide_error_std",
	                                                            "gate_model_errors",
	                                                            "slide_widens_position",
	                                                            "vy_huber",
	                                                            "s_std",
	                                                            "standstill_updates",
	                                                            "zupt_std",
	                                                            "vx_slip"};
	static const std::vector<std::string> imu_only = []
	{
		auto k = none_of_slip_aware;
		for (const char* x :
		     {"vx_std", "vx_rel", "vy_std", "vz_std", "response_time", "constraint_white_std",
		      "constraints_correct", "online_calibration", "s_anchor_std", "s_anchor_walk",
		      "wheel_scale_std", "wheel_scale_walk", "track_width_std", "track_width_walk",
		      "track_width_spread", "calibration_max_z", "calibration_min_yaw_rate",
		      "imu_pitch_std"})
			k.push_back(x);
		return k;
	}();
	static const std::vector<std::string> all;
	return c == Constraints::none ? imu_only : c == Constraints::no_slip ? none_of_slip_aware : all;
}

namespace
{
void loadConstraintStates(io::YamlSection& p, SlipAwareEKF::Parameters& o)
{
	if (!p.has("constraints_correct")) return;
	const auto names = p.strings(
	    "constraints_correct", {"position", "velocity", "tilt", "yaw", "accel_bias", "gyro_bias"});
	const auto has = [&](const char* n)
	{ return std::find(names.begin(), names.end(), n) != names.end(); };
	o.correct_position = has("position");
	o.correct_velocity = has("velocity");
	o.correct_tilt = has("tilt");
	o.correct_yaw = has("yaw");
	o.correct_accel_bias = has("accel_bias");
	o.correct_gyro_bias = has("gyro_bias");
}

using Params = SlipAwareEKF::Parameters;
/** What the filter is: its constraints, scheme, states and how slides enter it. */
void loadModel(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive();
	const std::vector<std::pair<std::string, Params::Constraints>> constraint_names = {
	    {"slip_aware", Params::Constraints::slip_aware},
	    {"no_slip", Params::Constraints::no_slip},
	    {"none", Params::Constraints::none}};
	o.constraints = p.choice("constraints", o.constraints, constraint_names);
	for (const auto& k : Params::inapplicableKeys(o.constraints))
		if (p.has(k))
			for (const auto& [name, c] : constraint_names)
				if (c == o.constraints) p.fail(k, "has no effect with constraints: " + name);
	o.scheme = static_cast<int>(p.integer("scheme", o.scheme, io::YamlSection::between(1, 3)));
	o.estimate_biases = p.boolean("estimate_biases", o.estimate_biases);
	o.model_errors = p.boolean("model_errors", o.model_errors);
	if (o.model_errors && !o.estimate_biases)
		p.fail("model_errors", "needs estimate_biases: true (the 20-state filter)");
	o.model_error_time = p.number("model_error_time", o.model_error_time, pos);
	o.constraint_white_std = p.number("constraint_white_std", o.constraint_white_std, pos);
	o.slide_error_std = p.number("slide_error_std", o.slide_error_std, pos);
	o.gate_model_errors = p.boolean("gate_model_errors", o.gate_model_errors);
	o.slide_widens_position = p.boolean("slide_widens_position", o.slide_widens_position);
}

/** The IMU's noise and the constraints' error σ. */
void loadNoise(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive(), nonneg = io::YamlSection::nonNegative();
	o.imu.accel_noise_density = p.number("accel_noise_density", o.imu.accel_noise_density, pos);
	o.imu.gyro_noise_density = p.number("gyro_noise_density", o.imu.gyro_noise_density, pos);
	o.imu.accel_bias_walk = p.number("accel_bias_walk", o.imu.accel_bias_walk, nonneg);
	o.imu.gyro_bias_walk = p.number("gyro_bias_walk", o.imu.gyro_bias_walk, nonneg);
	o.imu_noise_from_data = p.boolean("imu_noise_from_data", o.imu_noise_from_data);
	o.vx_std = p.number("vx_std", o.vx_std, pos);
	o.vx_rel = p.number("vx_rel", o.vx_rel, nonneg);
	o.vy_std = p.number("vy_std", o.vy_std, pos);
	o.s_std = p.number("s_std", o.s_std, nonneg);
	o.vy_huber = p.number("vy_huber", o.vy_huber, nonneg);
	o.response_time = p.number("response_time", o.response_time, nonneg);
	o.vz_std = p.number("vz_std", o.vz_std, pos);
}

/** The slide gate (ConstraintGate). */
void loadGate(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive(), nonneg = io::YamlSection::nonNegative();
	o.gate.raise = p.number("gate_raise", o.gate.raise, nonneg);
	o.gate.clear = p.number("gate_clear", o.gate.clear, nonneg);
	o.gate.time_constant = p.number("gate_time", o.gate.time_constant, nonneg);
	o.gate.max_duration = p.number("gate_max_time", o.gate.max_duration, pos);
	o.gate.holdoff = p.number("gate_holdoff", o.gate.holdoff, nonneg);
	if (o.gate.raise > 0 && o.gate.clear > o.gate.raise)
		p.fail("gate_clear", "must not exceed gate_raise");
}

/** Slips, timing, standstill updates and what the constraints may correct. */
void loadTimingAndStandstill(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive(), nonneg = io::YamlSection::nonNegative();
	o.vx_slip = p.choice("vx_slip", o.vx_slip,
	                     {{"true", Params::VxSlip::always},
	                      {"false", Params::VxSlip::never},
	                      {"auto", Params::VxSlip::automatic}});
	o.slip_time_constant = p.number("slip_time_constant", o.slip_time_constant, nonneg);
	o.min_rim_speed = p.number("min_rim_speed", o.min_rim_speed, pos);
	o.s_min_yaw_rate = p.number("s_min_yaw_rate", o.s_min_yaw_rate, pos);
	o.wheel_timeout = p.number("wheel_timeout", o.wheel_timeout, pos);
	o.max_gap = p.number("max_gap", o.max_gap, pos);
	o.alignment_time = p.number("alignment_time", o.alignment_time, nonneg);
	const std::string stamp = p.string("imu_timestamp", o.imu_timestamp_end ? "end" : "start");
	if (stamp != "end" && stamp != "start")
		p.fail("imu_timestamp", "must be 'end' or 'start', got '" + stamp + "'");
	o.imu_timestamp_end = stamp == "end";
	o.standstill_updates = p.boolean("standstill_updates", o.standstill_updates);
	o.standstill_settle = p.number("standstill_settle", o.standstill_settle, nonneg);
	o.zupt_std = p.number("zupt_std", o.zupt_std, pos);
	loadConstraintStates(p, o);
}

/** The online calibration and the IMU's mounting pitch. */
void loadCalibration(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive(), nonneg = io::YamlSection::nonNegative();
	o.online_calibration = p.choice("online_calibration", o.online_calibration,
	                                {{"true", Params::Calibration::on},
	                                 {"on", Params::Calibration::on},
	                                 {"false", Params::Calibration::off},
	                                 {"off", Params::Calibration::off},
	                                 {"auto", Params::Calibration::automatic}});
	if (p.has("s_anchor_std")) o.s_anchor_std = p.number("s_anchor_std", pos);
	o.s_anchor_walk = p.number("s_anchor_walk", o.s_anchor_walk, nonneg);
	o.wheel_scale_std = p.number("wheel_scale_std", o.wheel_scale_std, pos);
	o.wheel_scale_walk = p.number("wheel_scale_walk", o.wheel_scale_walk, nonneg);
	if (p.has("track_width_std")) o.track_width_std = p.number("track_width_std", pos);
	o.track_width_walk = p.number("track_width_walk", o.track_width_walk, nonneg);
	o.track_width_spread = p.number("track_width_spread", o.track_width_spread, pos);
	o.imu_pitch_std = p.number("imu_pitch_std", o.imu_pitch_std, nonneg);
	if (o.imu_pitch_std > 0 && !o.model_errors)
		p.fail("imu_pitch_std", "needs model_errors: true (a state of the 20-state filter)");
	for (const char* key : {"track_width_std", "track_width_walk", "track_width_spread"})
		if (p.has(key) && !o.model_errors)
			p.fail(key,
			       "needs model_errors: true (learned with the 20-state filter's wheel scale)");
	for (const auto& [key, on] : {std::pair{"gate_model_errors", o.gate_model_errors},
	                              std::pair{"slide_widens_position", o.slide_widens_position}})
		if (on && !o.model_errors)
			p.fail(key, "needs model_errors: true (the 20-state filter's e_x, e_y)");
	o.calibration_max_z = p.number("calibration_max_z", o.calibration_max_z, pos);
	o.calibration_min_yaw_rate =
	    p.number("calibration_min_yaw_rate", o.calibration_min_yaw_rate, nonneg);
}

/** The initial uncertainty. */
void loadInitialUncertainty(io::YamlSection& p, Params& o)
{
	const auto pos = io::YamlSection::positive();
	o.init_yaw_std = p.number("init_yaw_std", o.init_yaw_std, pos);
	o.init_velocity_std = p.number("init_velocity_std", o.init_velocity_std, pos);
	o.init_accel_bias_std = p.number("init_accel_bias_std", o.init_accel_bias_std, pos);
	o.init_gyro_bias_std = p.number("init_gyro_bias_std", o.init_gyro_bias_std, pos);
}

}  // namespace

void SlipAwareEKF::Parameters::loadFrom(io::YamlSection& p)
{
	loadModel(p, *this);
	loadNoise(p, *this);
	loadGate(p, *this);
	loadTimingAndStandstill(p, *this);
	loadCalibration(p, *this);
	loadInitialUncertainty(p, *this);
	p.rejectUnknownKeys();
}

MeasurementSet MeasurementSet::scheme(int n)
{
	MeasurementSet m;
	m.vz = m.vx = true;  // all three schemes: (5) and v_Bx
	m.vx_slip = n >= 2;  // 2, 3: with slip feedback (6)–(7)
	m.vy = n >= 3;       // 3: v_By from Ŝ(γ), (8)–(10)
	return m;
}

MeasurementSet SlipAwareEKF::measurementSet() const
{
	MeasurementSet m;
	switch (params_.constraints)
	{
		case Parameters::Constraints::slip_aware:
			m = MeasurementSet::scheme(params_.scheme);
			m.standstill = params_.standstill_updates;
			m.gated = true;
			break;
		case Parameters::Constraints::no_slip:
			m.vz = m.vx = true;  // no-slip wheel speed
			m.vy_zero = true;    // the nonholonomic "no lateral velocity" constraint
			break;
		case Parameters::Constraints::none:
			break;
	}
	return m;
}

}  // namespace skidloc
