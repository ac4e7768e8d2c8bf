#pragma once
// Publishes what the pipeline estimates: nav_msgs/Odometry on rt/skidloc/odom and
// geometry_msgs/PoseStamped on rt/skidloc/pose for every estimate (covariance of the pose
// from the filter), skidloc_msgs/SlideAlert on rt/skidloc/slide_alert when an alert starts
// and when it ends (transient-local: a subscriber that joins later gets the current one).

#include <skidloc/dds/dds_options.h>
#include <skidloc/estimation/estimator_state.h>
#include <skidloc/monitor/slide_monitor.h>

#include <memory>

namespace skidloc::dds
{
class StatePublisher
{
public:
	explicit StatePublisher(const DdsOptions& o);
	~StatePublisher();
	void publish(const estimation::EstimatorState& st);
	void publishAlert(const monitor::SlideEvent& e, bool started);
	std::size_t published() const;
	/** Waits until every reliable sample written is acknowledged by the matched readers (at
	 *  most `timeout` seconds); false on time-out. */
	bool flush(double timeout);

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};
}  // namespace skidloc::dds
