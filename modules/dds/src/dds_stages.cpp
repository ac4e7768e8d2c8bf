#include <skidloc/dds/configurable_dds.h>
#include <skidloc/dds/dds_stages.h>
#include <skidloc/dds/sensor_io.h>
#include <skidloc/dds/state_publisher.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/configurable_source.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/run.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

namespace skidloc::dds
{
using pipeline::PipelineRun;
using pipeline::SourceEnd;

void LatencyHistogram::add(double us)
{
	const double b = us > kMinUs ? std::ceil(std::log(us / kMinUs) / std::log(kGrowth)) : 0.0;
	++bins_[std::min<std::size_t>(kBins - 1, static_cast<std::size_t>(b))];
	++n_;
	max_ = std::max(max_, us);
}

double LatencyHistogram::quantile(double q) const
{
	if (!n_) return 0;
	// The rank of the sorted sample that quantile q is (as the sorted vector used to give).
	const auto rank = static_cast<std::uint64_t>(q * double(n_ - 1));
	std::uint64_t seen = 0;
	for (std::size_t k = 0; k < kBins; ++k)
		if ((seen += bins_[k]) > rank) return std::min(max_, kMinUs * std::pow(kGrowth, double(k)));
	return max_;
}

SourceEnd DdsSource::feed(PipelineRun& run, const std::atomic<bool>& stop)
{
	using Clock = std::chrono::steady_clock;
	std::mutex run_mutex, report_mutex;
	std::string error;
	std::optional<Clock::time_point> last_sample;
	auto sub = std::make_unique<dds::SensorSubscriber>(
	    opt_.dds, opt_.encoder_ticks_per_rev,
	    [&](const mrpt::serialization::CSerializable::Ptr& o)
	    {
		    std::lock_guard<std::mutex> l(run_mutex);
		    last_sample = Clock::now();
		    if (!error.empty()) return;
		    try
		    {
			    const auto t = Clock::now();
			    run.handle(o);
			    handling_.add(std::chrono::duration<double, std::micro>(Clock::now() - t).count());
		    }
		    catch (const std::exception& e)
		    {
			    error = io::oneLine(e);
		    }
	    },
	    [&](const std::string& line)
	    {
		    std::lock_guard<std::mutex> l(report_mutex);
		    std::cerr << "[live] " << line << "\n";
	    });
	if (!opt_.quiet)
		std::cerr << "[live] listening on " << opt_.dds.topic_imu << " and "
		          << opt_.dds.topic_joints << " (domain " << opt_.dds.domain_id << ", profile "
		          << opt_.dds.profile_file << "); Ctrl-C stops\n";
	while (!stop.load())
	{
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
		std::lock_guard<std::mutex> l(run_mutex);
		if (!error.empty()) break;
		if (opt_.idle_exit > 0 && last_sample &&
		    Clock::now() - *last_sample > std::chrono::duration<double>(opt_.idle_exit))
			break;
	}
	stats_ = sub->stats();
	sub.reset();  // no more callbacks from here on
	if (!error.empty()) throw std::runtime_error(error);
	SourceEnd end;
	end.interrupted = stop.load();
	return end;
}

void DdsSource::addToSummary(nlohmann::json& s) const
{
	if (!s.contains("dds")) s["dds"] = nlohmann::json::object();  // stages may have added theirs
	if (stats_.is_object())
		for (const auto& [k, v] : stats_.items()) s["dds"][k] = v;
	if (handling_.count())
		s["dds"]["handling_us"] = {{"median", handling_.quantile(0.5)},
		                           {"p99", handling_.quantile(0.99)},
		                           {"max", handling_.max()},
		                           {"samples", handling_.count()}};
}

DdsPublisherStage::DdsPublisherStage(const dds::DdsOptions& o, double flush_timeout)
    : pub_(std::make_unique<dds::StatePublisher>(o)), flush_timeout_(flush_timeout)
{
}
DdsPublisherStage::~DdsPublisherStage() = default;

void DdsPublisherStage::onEstimate(const estimation::EstimatorState& st,
                                   const pipeline::EstimateNotes&)
{
	pub_->publish(st);
}
void DdsPublisherStage::onAlert(const pipeline::AlertEvent& a)
{
	pub_->publishAlert(a.event, a.started);
}
void DdsPublisherStage::finish()
{
	pub_->flush(flush_timeout_);
}
void DdsPublisherStage::addToSummary(nlohmann::json& s) const
{
	s["dds"]["published_estimates"] = pub_->published();
}
}  // namespace skidloc::dds

IMPLEMENTS_MRPT_OBJECT(DdsPublisher, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(DdsSource, skidloc::ConfigurableSource, skidloc)
