#pragma once
// Sources created by class name from a config's `source:` entry, as stages are from its
// `pipeline:` and `stages:` lists, so that one config file describes a whole run
// (`skidloc run --config F`):
//
//   source:
//     class_name: skidloc::RawlogSource
//     params: {path: ../rawlogs/figure8.rawlog}    # relative to the config's folder
//
// `replay` is this run with a skidloc::RawlogSource made from its flags, `live` with a
// skidloc::DdsSource (libskidloc_dds) and the DDS publisher stage.

#include <skidloc/io/yaml_section.h>
#include <skidloc/pipeline/source.h>

#include <mrpt/rtti/CObject.h>

#include <memory>
#include <string>
#include <vector>

namespace skidloc
{
namespace pipeline
{
struct PipelineConfig;
struct PipelineOptions;
}  // namespace pipeline

/** A source created by class name. setUp() reads its params and makes the source it stands
 *  for (`source_`), to which the Source calls go; a class that is a source itself overrides
 *  them instead. */
class ConfigurableSource : public mrpt::rtti::CObject, public pipeline::Source
{
	DEFINE_VIRTUAL_MRPT_OBJECT(ConfigurableSource)
public:
	/** Reads `params` (unknown keys are errors: params.rejectUnknownKeys()) and opens the
	 *  input. Throws io::ConfigError naming the key, or the input's own error. */
	virtual void setUp(const pipeline::PipelineConfig& config,
	                   const pipeline::PipelineOptions& options, io::YamlSection& params) = 0;

	std::string summaryKey() const override { return source_->summaryKey(); }
	std::string name() const override { return source_->name(); }
	bool live() const override { return source_->live(); }
	bool complete() const override { return source_->complete(); }
	pipeline::SourceEnd feed(pipeline::PipelineRun& run, const std::atomic<bool>& stop) override
	{
		return source_->feed(run, stop);
	}
	void addToSummary(nlohmann::json& s) const override { source_->addToSummary(s); }
	std::shared_ptr<pipeline::ObjectRecycler> recycler() const override
	{
		return source_ ? source_->recycler() : nullptr;
	}

protected:
	std::unique_ptr<pipeline::Source> source_;  ///< made by setUp()
};

/** The rawlog source as a `source:` entry. params: path (required; relative to the config's
 *  folder), rate (0: at once, 1: real time), max_object_mb (256), allow_truncated (false),
 *  progress (false: a progress line on stderr when true and it is a terminal). */
class RawlogSource : public ConfigurableSource
{
	DEFINE_MRPT_OBJECT(RawlogSource, skidloc)
public:
	void setUp(const pipeline::PipelineConfig& config, const pipeline::PipelineOptions& options,
	           io::YamlSection& params) override;
};
}  // namespace skidloc

namespace skidloc::pipeline
{
/** The registered source classes. */
std::vector<std::string> registeredSources();
/** Creates and sets up c's `source:`. Throws io::ConfigError naming `source` when the config
 *  has none, `source.class_name` when it is not a registered source, or its key. */
std::shared_ptr<ConfigurableSource> createSource(const PipelineConfig& c, const PipelineOptions& o);
}  // namespace skidloc::pipeline
