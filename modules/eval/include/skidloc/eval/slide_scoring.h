#pragma once
// Event-level scoring of slide alerts (alerts.jsonl) against the true sliding intervals of the
// simulator (X.slides.json): an alert matches a true interval if they overlap.

#include <skidloc/eval/trajectory_metrics.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace skidloc::eval
{
struct Interval
{
	double start = 0, end = 0;  ///< [s]
	std::string cause = {};     ///< for alerts; "gap" or "jump" for skipped reference stretches
	/** For alerts: "slide", "stability_warning" or "wheel_slip" (alerts.jsonl's `kind`, or
	 *  kindOfCause() for files written before it). */
	std::string kind = {};
	/** For alerts: when the monitor raised it (alerts.jsonl's `raised`; NaN: its start, as for
	 *  files written before it) [s]. A latency counts from it. */
	double raised = std::numeric_limits<double>::quiet_NaN();
	double raisedAt() const { return std::isnan(raised) ? start : raised; }
};

/** The kind an alert cause belongs to: S_spike, lateral_cusum → slide; slip → wheel_slip;
 *  stability_margin → stability_warning (unknown causes: slide). */
std::string kindOfCause(const std::string& cause);
/** The kinds, in the order eval reports them. */
const std::vector<std::string>& alertKinds();

struct SlideScore
{
	std::size_t true_slides = 0, alerts = 0, warnings = 0;
	std::size_t detected = 0;          ///< true slides overlapped by at least one alert
	std::size_t matched_alerts = 0;    ///< alerts overlapping at least one true slide
	double precision = 1, recall = 1;  ///< 1 when there is nothing to count
	ErrorStats latency;  ///< first matching alert's start minus the true start [s] (may be < 0)
	std::vector<double> latencies;
	double false_alarms_per_minute = 0;  ///< unmatched alerts per minute of non-sliding driving
	std::size_t warnings_before_or_during_slides =
	    0;  ///< stability_margin warnings that overlap a slide
};

/** The "intervals" of X.slides.json. Throws io::InputError for a malformed file. */
std::vector<Interval> readSlides(const std::string& slides_json);
/** Its "skipped" stretches (a labeller's reference gaps and jumps; none in the simulator's). */
std::vector<Interval> readSkipped(const std::string& slides_json);
/** The ended events of alerts.jsonl (an event that started but never ended ends at its start). */
std::vector<Interval> readAlerts(const std::string& alerts_jsonl);

/** Every event counts as an alert (S_spike, slip and stability_margin); the warnings are also
 *  counted apart. `duration` is the length of the run [s]. Alerts that lie within a
 *  `skipped` stretch (the truth is not known there) are left out, and the skipped time is
 *  not quiet time. */
SlideScore scoreSlides(const std::vector<Interval>& truth, const std::vector<Interval>& alerts,
                       double duration, const std::vector<Interval>& skipped = {});
/** The same with the alerts of one kind alone. */
SlideScore scoreSlidesOfKind(const std::vector<Interval>& truth,
                             const std::vector<Interval>& alerts, const std::string& kind,
                             double duration, const std::vector<Interval>& skipped = {});
}  // namespace skidloc::eval
