// Stages created by class name from a config's `stages:` list, and the built-in ones.

#include <skidloc/dds/dds_options.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/dds_stages.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/source.h>

#include <mrpt/core/initializer.h>

IMPLEMENTS_VIRTUAL_MRPT_OBJECT(ConfigurableStage, mrpt::rtti::CObject, skidloc)

namespace skidloc
{
/** `stages: [{class_name: skidloc::DdsPublisher, params: {flush_timeout: 2.0}}]`: what
 *  `replay --dds` adds, with the config's `dds:` section. */
class DdsPublisher : public ConfigurableStage
{
	DEFINE_MRPT_OBJECT(DdsPublisher, skidloc)
public:
	std::string name() const override { return "dds_publisher"; }
	void initialize(const pipeline::PipelineConfig& c, const std::string&,
	                io::YamlSection& params) override
	{
		const double timeout =
		    params.number("flush_timeout", 2.0, io::YamlSection::between(0, 600));  // [s]
		params.rejectUnknownKeys();
		auto o = dds::DdsOptions::fromConfig(c.dds, c.file);
		if (o.profile_file.empty()) o.profile_file = dds::defaultProfilePath();
		impl_ = std::make_unique<pipeline::DdsPublisherStage>(o, timeout);
	}
	void onEstimate(const estimation::EstimatorState& st) override { impl_->onEstimate(st); }
	void onAlert(const monitor::SlideEvent& e, bool started) override
	{
		impl_->onAlert(e, started);
	}
	void finish() override { impl_->finish(); }
	void addToSummary(nlohmann::json& s) const override { impl_->addToSummary(s); }

private:
	std::unique_ptr<pipeline::DdsPublisherStage> impl_;
};
}  // namespace skidloc

IMPLEMENTS_MRPT_OBJECT(DdsPublisher, skidloc::ConfigurableStage, skidloc)

MRPT_INITIALIZER(skidloc_register_stages)
{
	mrpt::rtti::registerClass(CLASS_ID(skidloc::ConfigurableStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::DdsPublisher));
}

namespace skidloc::pipeline
{
std::vector<std::string> registeredStages()
{
	std::vector<std::string> names;
	for (const auto* c :
	     mrpt::rtti::getAllRegisteredClassesChildrenOf(CLASS_ID(skidloc::ConfigurableStage)))
		if (c->ptrCreateObject) names.emplace_back(c->className);
	return names;
}

std::shared_ptr<Stage> createStage(const PipelineConfig& config, const StageConfig& sc,
                                   const std::string& out_dir)
{
	const auto* id = mrpt::rtti::findRegisteredClass(sc.class_name);
	if (!id || !id->derivedFrom(CLASS_ID(skidloc::ConfigurableStage)) || !id->ptrCreateObject)
	{
		std::string known;
		for (const auto& n : registeredStages()) known += (known.empty() ? "" : ", ") + n;
		throw io::ConfigError(config.file + ": key '" + sc.path + ".class_name': '" +
		                      sc.class_name +
		                      (id ? "' is not a concrete skidloc::ConfigurableStage"
		                          : "' is not a registered stage (load the library that defines "
		                            "it with --plugins LIB.so)") +
		                      "; registered stages: " + (known.empty() ? "none" : known));
	}
	auto st = std::dynamic_pointer_cast<skidloc::ConfigurableStage>(id->createObject());
	io::YamlSection p(sc.params, config.file, sc.path + ".params");
	st->initialize(config, out_dir, p);
	return st;
}
}  // namespace skidloc::pipeline
