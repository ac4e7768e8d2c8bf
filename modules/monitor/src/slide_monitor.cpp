#include <skidloc/dynamics/friction.h>
#include <skidloc/monitor/slide_monitor.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace skidloc::monitor
{
using io::YamlSection;

const char* toString(SlideCause c)
{
	switch (c)
	{
		case SlideCause::S_spike:
			return "S_spike";
		case SlideCause::slip:
			return "slip";
		case SlideCause::stability_margin:
			return "stability_margin";
		case SlideCause::lateral_cusum:
			return "lateral_cusum";
	}
	return "?";
}

const char* toString(Severity s)
{
	switch (s)
	{
		case Severity::warning:
			return "warning";
		case Severity::alert:
			return "alert";
		case Severity::critical:
			return "critical";
	}
	return "?";
}

const char* toString(AlertKind k)
{
	switch (k)
	{
		case AlertKind::slide:
			return "slide";
		case AlertKind::stability_warning:
			return "stability_warning";
		case AlertKind::wheel_slip:
			return "wheel_slip";
	}
	return "?";
}

AlertKind kindOf(SlideCause c)
{
	switch (c)
	{
		case SlideCause::slip:
			return AlertKind::wheel_slip;
		case SlideCause::stability_margin:
			return AlertKind::stability_warning;
		default:
			return AlertKind::slide;
	}
}

void SlideMonitor::Parameters::loadFrom(YamlSection& p)
{
	const auto pos = YamlSection::positive(), nonneg = YamlSection::nonNegative();
	min_yaw_rate = p.number("min_yaw_rate", min_yaw_rate, pos);
	min_speed = p.number("min_speed", min_speed, nonneg);
	full_yaw_rate = p.number("full_yaw_rate", full_yaw_rate, pos);
	if (full_yaw_rate < min_yaw_rate) p.fail("full_yaw_rate", "must not be below min_yaw_rate");
	smoothing = p.number("smoothing", smoothing, nonneg);
	baseline = p.number("baseline", baseline, pos);
	if (baseline <= smoothing) p.fail("baseline", "must be longer than smoothing");
	residual_raise = p.number("residual_raise", residual_raise, pos);
	residual_clear = p.number("residual_clear", residual_clear, nonneg);
	residual_fall_raise = p.number("residual_fall_raise", residual_fall_raise, nonneg);
	residual_fall_clear = p.number("residual_fall_clear", residual_fall_clear, nonneg);
	fall_holdoff = p.number("fall_holdoff", fall_holdoff, nonneg);
	fall_reference_up = p.number("fall_reference_up", fall_reference_up, nonneg);
	if (fall_reference_up > baseline) p.fail("fall_reference_up", "must not exceed baseline");
	innovation_raise = p.number("innovation_raise", innovation_raise, pos);
	innovation_clear = p.number("innovation_clear", innovation_clear, nonneg);
	innovation_min_residual = p.number("innovation_min_residual", innovation_min_residual, nonneg);
	slip_raise = p.number("slip_raise", slip_raise, pos);
	slip_settle = p.number("slip_settle", slip_settle, nonneg);
	transient_accel = p.number("transient_accel", transient_accel, nonneg);
	transient_hold = p.number("transient_hold", transient_hold, nonneg);
	slip_clear = p.number("slip_clear", slip_clear, nonneg);
	margin_raise = p.number("margin_raise", margin_raise, YamlSection::between(-1, 10));
	margin_clear = p.number("margin_clear", margin_clear, YamlSection::between(-1, 10));
	stability_model = p.string("stability_model", stability_model);
	if (stability_model != "paper" && stability_model != "derived")
		p.fail("stability_model", "must be paper or derived, got '" + stability_model + "'");
	stability_terrain = p.string("stability_terrain", stability_terrain);
	if (!dynamics::builtinMaterials().count(stability_terrain))
		p.fail("stability_terrain",
		       "must be concrete, grass, gravel or sand, got '" + stability_terrain + "'");
	min_duration = p.number("min_duration", min_duration, nonneg);
	min_wheel_intervals = p.number("min_wheel_intervals", min_wheel_intervals, nonneg);
	start_settle = p.number("start_settle", start_settle, nonneg);
	clear_duration = p.number("clear_duration", clear_duration, nonneg);
	merge_gap = p.number("merge_gap", merge_gap, nonneg);
	detector = p.choice<Detector>(
	    "slide_detector", detector,
	    {{"cusum", Detector::cusum}, {"s_spike", Detector::s_spike}, {"both", Detector::both}});
	cusum.reference = p.number("cusum_reference", cusum.reference, nonneg);
	cusum.threshold = p.number("cusum_threshold", cusum.threshold, pos);
	cusum.clear_time = p.number("cusum_clear", cusum.clear_time, nonneg);
	if (residual_clear > residual_raise) p.fail("residual_clear", "must not exceed residual_raise");
	if (residual_fall_raise > 0 && residual_fall_clear > residual_fall_raise)
		p.fail("residual_fall_clear", "must not exceed residual_fall_raise");
	if (innovation_clear > innovation_raise)
		p.fail("innovation_clear", "must not exceed innovation_raise");
	if (slip_clear > slip_raise) p.fail("slip_clear", "must not exceed slip_raise");
	if (margin_clear < margin_raise)
		p.fail("margin_clear",
		       "must not be below margin_raise (warn below raise, clear above clear)");
	p.rejectUnknownKeys();
}

namespace
{
/** S evidence is normalised so that 1 is the raise level of each signal. */
double sClearRatio(const SlideMonitor::Parameters& p)
{
	const double ratio =
	    std::max(p.residual_clear / p.residual_raise, p.innovation_clear / p.innovation_raise);
	return p.residual_fall_raise > 0
	           ? std::max(ratio, p.residual_fall_clear / p.residual_fall_raise)
	           : ratio;
}
}  // namespace

SlideMonitor::SlideMonitor(const Parameters& p, double min_stable_radius, Sink sink)
    : SlideMonitor(
          p, [min_stable_radius](double, double) { return min_stable_radius; }, std::move(sink))
{
}

SlideMonitor::SlideMonitor(const Parameters& p, MinStableRadius min_stable_radius, Sink sink)
    : p_(p),
      min_radius_(std::move(min_stable_radius)),
      s_clear_ratio_(sClearRatio(p)),
      sink_(std::move(sink)),
      s_spike_{SlideCause::S_spike,
               Hysteresis(1.0, s_clear_ratio_, p.min_duration, p.clear_duration),
               {},
               {}},
      slip_{SlideCause::slip,
            Hysteresis(p.slip_raise, p.slip_clear, p.min_duration, p.clear_duration),
            {},
            {}},
      margin_{SlideCause::stability_margin,
              Hysteresis(-p.margin_raise, -p.margin_clear, p.min_duration, p.clear_duration),
              {},
              {}},
      lateral_{SlideCause::lateral_cusum, Hysteresis(0, 0, 0, 0), {}, {}},
      cusum_(p.cusum)
{
}

void SlideMonitor::onWheels(const estimation::WheelSpeedSample& s, double r, double W)
{
	// The data's own wheel interval (gaps of a second or more are stops of the logger).
	if (const double gap = s.t - wheel_t_; gap > 0 && gap < 1.0)
		wheel_interval_ =
		    wheel_interval_ > 0 ? wheel_interval_ + 0.1 * (gap - wheel_interval_) : gap;
	if (!(s.t <= wheel_t_)) wheel_t_ = s.t;
	// The wheel-driven causes' evidence must outlast min_wheel_intervals of them.
	const double wheel_min_duration =
	    std::max(p_.min_duration, p_.min_wheel_intervals * wheel_interval_);
	s_spike_.h.setMinDuration(wheel_min_duration);
	slip_.h.setMinDuration(wheel_min_duration);
	// The commanded turn, without slip: y_Gc = (W/2)(ω_L + ω_R)/(ω_R − ω_L) (docs/equations.md).
	const double moving = std::abs(s.omega_l) + std::abs(s.omega_r);
	const double diff = s.omega_r - s.omega_l;
	commanded_radius_ = (moving * r < 0.05 || std::abs(diff) < 1e-6)
	                        ? 1e9
	                        : 0.5 * W * (s.omega_l + s.omega_r) / diff;
	r_min_ = commanded_radius_ < 1e9 ? min_radius_(s.omega_l, s.omega_r) : 0.0;
	// The rim speed's rate of change over 0.1 s or more (a coarse encoder's single readings
	// jump by a tick).
	const double speed = 0.5 * r * (s.omega_l + s.omega_r), span = s.t - speed_ref_t_;
	if (speed_ref_t_ < 0 || span > 0.5)
		speed_ref_ = speed, speed_ref_t_ = s.t;
	else if (span >= 0.1)
	{
		if (p_.transient_accel > 0 && std::abs(speed - speed_ref_) / span > p_.transient_accel)
			transient_until_ = s.t + p_.transient_hold;
		speed_ref_ = speed, speed_ref_t_ = s.t;
	}
}

bool SlideMonitor::sliding() const
{
	return s_spike_.open.has_value() || slip_.open.has_value() || lateral_.open.has_value();
}

SlideMonitor::SRise SlideMonitor::smoothS(const estimation::EstimatorState& st)
{
	const double dt = smoothed_ ? std::max(0.0, st.t - last_t_) : 0.0;
	const auto gain = [&](double tau)
	{ return !smoothed_ ? 1.0 : (tau > 0 ? dt / (tau + dt) : 1.0); };
	SRise r;
	r.residual = st.s_measured - st.s_hat;
	// The residual in proportion to how well S is known (its error ∝ 1/|ψ̇|).
	const double evidence = r.residual * std::min(1.0, std::abs(st.yaw_rate) / p_.full_yaw_rate);
	const double inn = std::isfinite(st.innovation.y()) ? std::abs(st.innovation.y()) : 0.0;
	// After S went unobserved (a straight stretch, a stop) for longer than the smoothing,
	// the baselines belong to another turn: the evidence starts afresh against the model
	// itself (baseline 0: S = Ŝ(γ), innovation 0), not against what S was then.
	if (smoothed_ && st.t - last_valid_t_ > std::max(0.2, 4 * p_.smoothing))
		residual_ = evidence, innovation_ = inn,
		residual_base_ = innovation_base_ = fall_reference_ = 0.0;
	last_valid_t_ = st.t;
	residual_ += gain(p_.smoothing) * (evidence - residual_);
	residual_base_ += gain(p_.baseline) * (evidence - residual_base_);
	innovation_ += gain(p_.smoothing) * (inn - innovation_);
	innovation_base_ += gain(p_.baseline) * (inn - innovation_base_);
	const double up = residual_ > fall_reference_ ? p_.fall_reference_up : p_.baseline;
	fall_reference_ += gain(up) * (residual_ - fall_reference_);
	r.residual_rise = residual_ - residual_base_;
	r.innovation_rise = innovation_ - innovation_base_;
	smoothed_ = true;
	return r;
}

double SlideMonitor::sEvidence(const SRise& r, bool s_valid, double t)
{
	const bool corroborated = r.residual_rise >= p_.innovation_min_residual;
	const double rise = std::max(r.residual_rise / p_.residual_raise,
	                             corroborated ? r.innovation_rise / p_.innovation_raise : 0.0);
	if (rise >= s_clear_ratio_) last_rise_t_ = t;
	const bool fall_counts =
	    p_.residual_fall_raise > 0 && !(t - last_rise_t_ < p_.fall_holdoff);  // NaN: no rise yet
	// A fall counts from the recent high or from the model, whichever is lower: S coming back
	// down to Ŝ(γ) after a spike is the end of a slide, not a new one.
	const double fall = s_valid ? std::min(fall_reference_, 0.0) - residual_ : 0.0;
	return std::max(rise, fall_counts ? fall / p_.residual_fall_raise : 0.0);
}

bool SlideMonitor::update(const estimation::EstimatorState& st)
{
	if (!std::isfinite(st.t) || !st.position.allFinite() || !st.velocity_body.allFinite() ||
	    !std::isfinite(st.yaw_rate))
	{
		++skipped_;
		return sliding();
	}
	// While the estimate settles (start_settle) its S is a converging guess: ignored, and the
	// baselines start afresh after.
	if (std::isnan(first_t_)) first_t_ = st.t;
	const bool settling = st.t - first_t_ < p_.start_settle;
	// S = −v_Gy/ψ̇ means nothing when the robot barely turns or moves: the monitor never
	// divides by a small yaw rate, it ignores S there (and holds its baselines).
	const bool s_valid = !settling && std::isfinite(st.s_measured) && std::isfinite(st.s_hat) &&
	                     std::abs(st.yaw_rate) >= p_.min_yaw_rate &&
	                     std::abs(st.velocity_body.x()) >= p_.min_speed && st.t > transient_until_;
	const SRise rise = s_valid ? smoothS(st) : SRise{};
	last_t_ = st.t;
	const bool moving = std::abs(st.velocity_body.x()) >= p_.min_speed;
	if (!moving)
		moving_since_ = NAN;
	else if (std::isnan(moving_since_))
		moving_since_ = st.t;
	const bool settled = moving && st.t - moving_since_ >= p_.slip_settle;
	const double slip = std::max(std::isfinite(st.slip_l) ? std::abs(st.slip_l) : 0.0,
	                             std::isfinite(st.slip_r) ? std::abs(st.slip_r) : 0.0);
	// |R|/R_min − 1 with R_min of (31) or of the derived condition; R_min = 0: nothing to warn.
	const double margin = r_min_ > 0 ? std::abs(commanded_radius_) / r_min_ - 1.0
	                                 : std::numeric_limits<double>::max();
	const double s_evidence = sEvidence(rise, s_valid, st.t);
	using D = Parameters::Detector;
	step(s_spike_, st, p_.detector != D::cusum ? s_evidence : 0.0);
	step(slip_, st, settled && !settling ? slip : 0.0);
	step(margin_, st, -margin);
	if (p_.detector != D::s_spike)
		stepLateral(st, !settling && (moving || std::abs(st.yaw_rate) >= p_.min_yaw_rate));
	for (Channel* c : {&s_spike_, &slip_, &margin_, &lateral_})
		if (c->open)
		{
			auto& e = *c->open;
			if (s_valid)
			{
				e.peak_S = std::max(e.peak_S, st.s_measured);
				if (std::abs(rise.residual) > std::abs(e.peak_residual))
					e.peak_residual = rise.residual;
			}
			e.max_slip = std::max(e.max_slip, slip);
			e.min_margin = std::min(e.min_margin, margin);
		}
	return sliding();
}

void SlideMonitor::stepLateral(const estimation::EstimatorState& st, bool moving)
{
	flushEnded(lateral_, st.t, false);
	const double sd = st.innovation_std.y();
	const double z = moving && std::isfinite(st.innovation.y()) && std::isfinite(sd) && sd > 0
	                     ? st.innovation.y() / sd
	                     : std::numeric_limits<double>::quiet_NaN();
	if (const auto tr = cusum_.update(st.t, z))
		transition(lateral_, st, tr->raised, tr->raised ? tr->onset : tr->t);
}

void SlideMonitor::step(Channel& c, const estimation::EstimatorState& st, double value)
{
	flushEnded(c, st.t, false);
	if (const auto tr = c.h.update(st.t, value)) transition(c, st, tr->raised, tr->t);
}

void SlideMonitor::transition(Channel& c, const estimation::EstimatorState& st, bool raised,
                              double t)
{
	if (raised)
	{
		if (c.ended && t - c.ended->end < p_.merge_gap)
		{
			c.open = c.ended;  // close to the previous one: the same event goes on
			c.ended.reset();
			return;
		}
		flushEnded(c, st.t, true);
		SlideEvent e;
		e.cause = c.cause;
		e.severity = c.cause == SlideCause::stability_margin ? Severity::warning : Severity::alert;
		e.start = e.end = t;
		e.raised = st.t;
		e.x = st.position.x();
		e.y = st.position.y();
		e.min_margin = 1e9;
		c.open = e;
		++counts_[c.cause];
		sink_(e, true);
	}
	else if (c.open)
	{
		c.open->end = t;
		c.ended = c.open;
		c.open.reset();
	}
}

void SlideMonitor::flushEnded(Channel& c, double t, bool force)
{
	if (!c.ended || (!force && t - c.ended->end < p_.merge_gap)) return;
	auto& e = *c.ended;
	if (e.cause != SlideCause::stability_margin &&
	    (std::abs(e.peak_residual) >= 2 * p_.residual_raise || e.max_slip >= 2 * p_.slip_raise))
		e.severity = Severity::critical;
	sink_(e, false);
	c.ended.reset();
}

void SlideMonitor::finish()
{
	for (Channel* c : {&s_spike_, &slip_, &margin_, &lateral_})
	{
		if (c->open)
		{
			c->open->end = last_t_;
			c->ended = c->open;
			c->open.reset();
		}
		flushEnded(*c, last_t_, true);
	}
}
}  // namespace skidloc::monitor
