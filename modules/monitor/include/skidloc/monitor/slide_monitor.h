#pragma once
// The slide monitor (paper §IV-B, §V Fig. 6): raises alert events when the estimator's state
// shows the robot sliding — S far above or below Ŝ(γ) or a large v_By innovation ("S_spike"), a
// large slip estimate ("slip") — and a warning when the commanded turn comes close to the
// smallest stable radius, of (31) or of the derived condition ("stability_margin"), which can
// come before any sliding.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/estimation/samples.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/monitor/cusum.h>
#include <skidloc/monitor/hysteresis.h>

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace skidloc::monitor
{
/** What raised an event. Its name (toString) is what alerts.jsonl, summary.json and the DDS
 *  SlideAlert carry. */
enum class SlideCause
{
	S_spike,           ///< S far from Ŝ(γ), or a large v_By innovation with it
	slip,              ///< a large slip estimate
	stability_margin,  ///< the commanded turn close to the smallest stable radius (a warning)
	lateral_cusum      ///< the v_By residual out by several of the filter's σ, for a while
};
enum class Severity
{
	warning,  ///< a stability margin
	alert,    ///< a slide
	critical  ///< a slide whose evidence reached twice the raise level
};
/** What an event tells a subscriber (issue 33): the robot slides, the turn is tighter than the
 *  stability condition allows (it may slide next), or a wheel slips (the robot may still go
 *  where it steers). A subscriber that acts on slides takes `slide` alone. */
enum class AlertKind
{
	slide,              ///< S_spike (and the lateral CUSUM)
	stability_warning,  ///< stability_margin
	wheel_slip          ///< slip
};
AlertKind kindOf(SlideCause c);

/** "S_spike", "slip", "stability_margin", "lateral_cusum"; "warning", "alert", "critical"; "slide",
 *  "stability_warning", "wheel_slip". */
const char* toString(SlideCause c);
const char* toString(Severity s);
const char* toString(AlertKind k);

struct SlideEvent
{
	SlideCause cause = SlideCause::S_spike;
	Severity severity = Severity::alert;
	double start = 0, end = 0;  ///< [s]; start: when the evidence began (the CUSUM's onset)
	/** When the monitor raised it [s]: what an operator hears, and what a latency counts. */
	double raised = 0;
	double peak_S = 0;         ///< largest measured S during the event [m]
	double peak_residual = 0;  ///< S − Ŝ(γ) of largest magnitude (< 0: S fell below) [m]
	double max_slip = 0;       ///< largest |λ| [–]
	double x = 0, y = 0;       ///< position of G at the start [m]
	double min_margin = 0;     ///< smallest |R|/R_min − 1 (R_min of monitor.stability_model)
};

class SlideMonitor
{
public:
	struct Parameters
	{
		double min_yaw_rate = 0.3;  ///< S is only used above this |ψ̇| [rad/s]
		double min_speed = 0.1;     ///< ... and this forward speed [m/s]
		/** Below this |ψ̇| the S residual counts with weight |ψ̇|/full_yaw_rate [rad/s]:
		 *  S = −v_Gy/ψ̇, so an error of the filter's lateral velocity grows in S as 1/|ψ̇|
		 *  (a turn winding down made S climb without any slide). */
		double full_yaw_rate = 0.6;
		double smoothing = 0.05;  ///< time constant of the low-pass on the evidence [s]
		/** Time constant of the slow baseline subtracted from the evidence [s]: a slide makes
		 *  S jump within tenths of a second, while filter drift moves it over seconds. */
		double baseline = 1.0;
		double residual_raise = 0.04, residual_clear = 0.02;  ///< rise of S − Ŝ(γ) [m]
		/** Fall of S − Ŝ(γ) below its recent high or below 0, whichever is lower [m] (0: falls
		 *  are no evidence). A slide can move the ICR backwards too: front wheels washing out
		 *  on sand while the rear ones grip (a robot with its mass centre behind G). */
		double residual_fall_raise = 0.0325, residual_fall_clear = 0.02;
		/** The recent high a fall counts from follows the evidence up with this time constant
		 *  and down with `baseline` [s]. S comes back up slowly after a slide; a baseline that
		 *  lagged below it hid the fall at the next sand entry. */
		double fall_reference_up = 0.2;
		/** Falls are ignored for this long after S last rose above its clear level [s]: when
		 *  a slide ends, the filter's S comes back from the spike and undershoots Ŝ(γ). */
		double fall_holdoff = 1.5;
		double innovation_raise = 0.06,
		       innovation_clear = 0.03;  ///< rise of |v_By innovation| [m/s]
		/** The innovation counts only while S − Ŝ(γ) has risen at least this much too [m]:
		 *  a filter pulled by the v_By constraint moves S a little as well (0: no such test). */
		double innovation_min_residual = 0.02;
		double slip_raise = 0.35, slip_clear = 0.25;  ///< |λ| [–]
		/** Slip counts only after the robot has been moving (|v_x| ≥ min_speed) this long: the
		 *  low-passed slip estimates overshoot while the wheels spin up from rest [s]. */
		double slip_settle = 1.0;
		/** S is ignored while the wheels' mean rim speed changes faster than this [m/s²] and
		 *  for transient_hold [s] after: starting or stopping, the body lags the wheels, and
		 *  S = −v_Gy/ψ̇ of a decelerating turn is no slide (0: no such test). */
		double transient_accel = 0.0, transient_hold = 0.2;
		double margin_raise = 0.1, margin_clear = 0.15;  ///< |R|/R_min − 1 [–]: warn below
		/** Which R_min the margin uses: "paper", eq. (31) (one radius for the robot), or
		 *  "derived", the smallest no-slip radius whose steady turn keeps every wheel within its
		 *  friction peak at the commanded speed on stability_terrain (docs/equations.md):
		 *  minStableRadiusFor(). */
		std::string stability_model = "derived";
		std::string stability_terrain = "concrete";  ///< a built-in material, for "derived"
		double min_duration = 0.1;                   ///< evidence must last this long to raise [s]
		/** ... and, for the wheel-driven causes (S_spike, slip), this many of the data's own
		 *  wheel intervals [–]: at a Husky's 6.5 Hz one reading lasts 0.15 s, and a "slide"
		 *  raised on one or two wheel readings is no evidence (0: min_duration alone). */
		double min_wheel_intervals = 2.0;
		/** Nothing raises a slide or slip alert during the estimate's first seconds [s]: a
		 *  recording that starts in motion leaves the filter converging from a guess, and its
		 *  first lateral velocities are no slide (0: from the first state). */
		double start_settle = 2.0;
		double clear_duration = 0.3;  ///< and stay below the clear level this long to end [s]
		double merge_gap = 0.5;       ///< events of one cause closer than this are one event [s]
		/** What raises slide alerts: `s_spike`, S − Ŝ(γ) and the v_By innovation in centimetres
		 *  (tuned on the simulated robots; the default); `cusum`, the CUSUM of the lateral
		 *  constraint's residual in units of the filter's own σ (Cusum: thresholds that do not
		 *  depend on the robot's size; docs/results.md "Slide alerts by kind" for what each
		 *  gives where); `both`. */
		enum class Detector
		{
			cusum,
			s_spike,
			both
		} detector = Detector::s_spike;
		Cusum::Parameters cusum;  ///< cusum_reference [σ], cusum_threshold [σ·s], cusum_clear [s]

		/** Reads `monitor:` keys; clear levels above raise levels or negative times are errors. */
		void loadFrom(io::YamlSection& p);
	};

	using Sink = std::function<void(const SlideEvent&, bool started)>;
	/** R_min [m] for the wheel speeds ω_L, ω_R [rad/s] of the commanded turn. */
	using MinStableRadius = std::function<double(double omega_l, double omega_r)>;

	/** `min_stable_radius` for each commanded turn; `sink` gets each event when it starts and
	 *  when it ends. */
	SlideMonitor(const Parameters& p, MinStableRadius min_stable_radius, Sink sink);
	/** The same with one R_min [m] for every turn, as (31) gives. */
	SlideMonitor(const Parameters& p, double min_stable_radius, Sink sink);
	/** R_min of the stability margin for `robot`, as p.stability_model chooses: eq. (31), one
	 *  radius, or the derived boundary on p.stability_terrain for each commanded turn. */
	static MinStableRadius minStableRadiusFor(const io::RobotConfig& robot, const Parameters& p);

	void onWheels(const estimation::WheelSpeedSample& s, double wheel_radius, double track_width);
	/** Returns the slide flag for this state (an S_spike or slip event is active). */
	bool update(const estimation::EstimatorState& st);
	/** Ends open events at the last time seen. */
	void finish();

	std::size_t skipped() const { return skipped_; }
	/** Events started, by cause (causes without any are absent). */
	const std::map<SlideCause, std::size_t>& counts() const { return counts_; }

private:
	struct Channel
	{
		SlideCause cause;
		Hysteresis h;
		std::optional<SlideEvent> open, ended;  ///< `ended` waits merge_gap before it is final
	};
	Parameters p_;
	MinStableRadius min_radius_;
	double r_min_ = 0;      ///< of the last commanded turn [m]
	double s_clear_ratio_;  ///< clear level of the S evidence (1: its raise level)
	Sink sink_;
	Channel s_spike_, slip_, margin_, lateral_;
	Cusum cusum_;
	double residual_ = 0, innovation_ = 0, residual_base_ = 0, innovation_base_ = 0, last_t_ = 0;
	double fall_reference_ = 0;  ///< the evidence's recent high (fall_reference_up)
	bool smoothed_ = false;
	double commanded_radius_ = 1e9;
	std::size_t skipped_ = 0;
	std::map<SlideCause, std::size_t> counts_;
	double moving_since_ = NAN;                ///< since when |v_x| ≥ min_speed (NaN: not moving)
	double last_rise_t_ = NAN;                 ///< last time S rose above its clear level
	double last_valid_t_ = NAN;                ///< last time S was observed
	double transient_until_ = -INFINITY;       ///< S ignored until then [s]
	double speed_ref_ = 0, speed_ref_t_ = -1;  ///< the rim speed 0.1 s or more ago [m/s, s]
	double wheel_t_ = NAN;                     ///< last wheel reading [s]
	double wheel_interval_ = 0;  ///< the data's wheel interval, a running mean [s] (0: unknown)
	double first_t_ = NAN;       ///< first state [s]

	/** What the S channel found in one estimate: S − Ŝ(γ) and the rises of its smoothed
	 *  evidence and of the v_By innovation above their baselines. */
	struct SRise
	{
		double residual = 0, residual_rise = 0, innovation_rise = 0;
	};
	/** An S_spike or slip event, or the CUSUM's, is open. */
	bool sliding() const;
	/** Smooths S − Ŝ(γ) and the innovation of an estimate whose S is valid (their baselines). */
	SRise smoothS(const estimation::EstimatorState& st);
	/** The S channel's evidence in units of its raise level: the rise, or a fall once the
	 *  hold-off after the last rise is over. */
	double sEvidence(const SRise& r, bool s_valid, double t);
	void step(Channel& c, const estimation::EstimatorState& st, double value);
	/** The CUSUM channel: z = v_By residual / its σ while the robot moves. */
	void stepLateral(const estimation::EstimatorState& st, bool moving);
	/** A channel's transition (raised at `start`, or cleared at `t`) into its events. */
	void transition(Channel& c, const estimation::EstimatorState& st, bool raised, double t);
	void flushEnded(Channel& c, double t, bool force);
};
}  // namespace skidloc::monitor
