#pragma once
// The pipeline's DDS ends, kept here with the rest of the middleware (the pipeline does not
// link Fast DDS): `live`'s source (sensor_msgs/Imu on rt/imu/data, sensor_msgs/JointState on
// rt/joint_states, point clouds and their mounts) and the stage that publishes every estimate
// (nav_msgs/Odometry, geometry_msgs/PoseStamped) and slide alert (skidloc_msgs/SlideAlert);
// `skidloc::DdsPublisher`, the stage a config lists, is registered by this library.

#include <skidloc/dds/dds_options.h>
#include <skidloc/pipeline/source.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace skidloc::dds
{
class StatePublisher;

/** Per-sample handling times in constant memory (a live run may last for days): log-spaced
 *  bins 1 % wide from 0.1 µs to 10 s, so quantiles are within 1 %; the maximum is exact. */
class LatencyHistogram
{
public:
	void add(double us);
	std::uint64_t count() const { return n_; }
	/** The upper edge of the bin holding quantile q (0..1) [µs]; 0 when empty. */
	double quantile(double q) const;
	double max() const { return max_; }

private:
	static constexpr double kMinUs = 0.1, kGrowth = 1.01;
	static constexpr std::size_t kBins = 1900;  ///< 0.1 µs · 1.01^1900 > 10 s
	std::array<std::uint64_t, kBins> bins_{};
	std::uint64_t n_ = 0;
	double max_ = 0;
};

struct DdsSourceOptions
{
	dds::DdsOptions dds;
	long encoder_ticks_per_rev = 0;  ///< robot.yaml's: JointState positions → ticks
	double idle_exit = 0;            ///< stop this long after the last sample [s]; 0: never
	bool quiet = false;              ///< no status lines on stderr
};

/** Samples are handled on the DDS thread that delivered them, under one lock: no hand-over to
 *  another thread, whose wake-up would add to the latency. */
class DdsSource : public pipeline::Source
{
public:
	explicit DdsSource(DdsSourceOptions o) : opt_(std::move(o)) {}

	std::string summaryKey() const override { return "source"; }
	std::string name() const override { return "dds"; }
	bool live() const override { return true; }
	bool complete() const override { return false; }
	/** Until `stop`, idle_exit seconds without a sample, or the first error in handling one
	 *  (thrown). */
	pipeline::SourceEnd feed(pipeline::PipelineRun& run, const std::atomic<bool>& stop) override;
	/** "dds": the subscriber's statistics and "handling_us" (median, p99, max). */
	void addToSummary(nlohmann::json& s) const override;

private:
	const DdsSourceOptions opt_;
	nlohmann::json stats_;
	LatencyHistogram handling_;  ///< per sample: pipeline and publication, inside skidloc
};

/** Publishes every estimate and alert; at the end waits up to `flush_timeout` seconds for
 *  the readers' acknowledgements. summary.json: "dds": {"published_estimates"}. */
class DdsPublisherStage : public pipeline::Stage, public pipeline::Sink
{
public:
	DdsPublisherStage(const dds::DdsOptions& o, double flush_timeout);
	~DdsPublisherStage() override;
	std::string name() const override { return "dds_publisher"; }
	void onEstimate(const estimation::EstimatorState& st, const pipeline::EstimateNotes&) override;
	void onAlert(const pipeline::AlertEvent& a) override;
	void finish() override;
	void addToSummary(nlohmann::json& s) const override;

private:
	std::unique_ptr<dds::StatePublisher> pub_;
	const double flush_timeout_;
};
}  // namespace skidloc::dds
