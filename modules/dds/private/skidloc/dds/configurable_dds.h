#pragma once
// The DDS ends as a config's entries, created by class name: skidloc::DdsPublisher (a stage of
// `stages:`) and skidloc::DdsSource (`source:`). Defined here for register.cpp and
// dds_stages.cpp.

#include <skidloc/dds/dds_stages.h>
#include <skidloc/pipeline/configurable_source.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/run.h>

#include <memory>

namespace skidloc
{
/** `stages: [{class_name: skidloc::DdsPublisher, params: {flush_timeout: 2.0}}]`: what
 *  `replay --dds` adds, with the config's `dds:` section. */
class DdsPublisher : public ConfigurableStage, public pipeline::Sink
{
	DEFINE_MRPT_OBJECT(DdsPublisher, skidloc)
public:
	std::string name() const override { return "dds_publisher"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override
	{
		const pipeline::PipelineConfig& c = ctx.config;
		const double timeout =
		    params.number("flush_timeout", 2.0, io::YamlSection::between(0, 600));  // [s]
		params.rejectUnknownKeys();
		auto o = dds::DdsOptions::fromConfig(c.dds, c.file);
		if (o.profile_file.empty()) o.profile_file = dds::defaultProfilePath();
		impl_ = std::make_unique<dds::DdsPublisherStage>(o, timeout);
	}
	void onEstimate(const estimation::EstimatorState& st,
	                const pipeline::EstimateNotes& notes) override
	{
		impl_->onEstimate(st, notes);
	}
	void onAlert(const pipeline::AlertEvent& a) override { impl_->onAlert(a); }
	void finish() override { impl_->finish(); }
	void addToSummary(nlohmann::json& s) const override { impl_->addToSummary(s); }

private:
	std::unique_ptr<dds::DdsPublisherStage> impl_;
};
}  // namespace skidloc

namespace skidloc
{
/** `source: {class_name: skidloc::DdsSource, params: {idle_exit: 0, quiet: false}}`: what
 *  `live` runs, with the config's `dds:` section (its topics, domain and profile). */
class DdsSource : public ConfigurableSource
{
	DEFINE_MRPT_OBJECT(DdsSource, skidloc)
public:
	void setUp(const pipeline::PipelineConfig& c, const pipeline::PipelineOptions&,
	           io::YamlSection& params) override
	{
		dds::DdsSourceOptions o;
		o.idle_exit = params.number("idle_exit", 0.0, io::YamlSection::nonNegative());  // [s]
		o.quiet = params.boolean("quiet", false);
		params.rejectUnknownKeys();
		o.dds = dds::DdsOptions::fromConfig(c.dds, c.file);
		if (o.dds.profile_file.empty()) o.dds.profile_file = dds::defaultProfilePath();
		o.encoder_ticks_per_rev = c.robot.encoder_ticks_per_rev;
		source_ = std::make_unique<dds::DdsSource>(o);
	}
};
}  // namespace skidloc
