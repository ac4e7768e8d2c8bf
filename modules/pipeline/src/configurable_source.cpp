#include <skidloc/io/class_cast.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/configurable_source.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/rawlog_source.h>
#include <skidloc/pipeline/run.h>

#include <filesystem>

IMPLEMENTS_VIRTUAL_MRPT_OBJECT(ConfigurableSource, mrpt::rtti::CObject, skidloc)
IMPLEMENTS_MRPT_OBJECT(RawlogSource, skidloc::ConfigurableSource, skidloc)

namespace skidloc
{
void RawlogSource::setUp(const pipeline::PipelineConfig& config,
                         const pipeline::PipelineOptions& options, io::YamlSection& params)
{
	pipeline::RawlogSourceOptions o;
	std::filesystem::path path = params.string("path");
	if (path.is_relative() && !config.file.empty())
		path = std::filesystem::path(config.file).parent_path() / path;
	o.path = path.string();
	o.rate = params.number("rate", o.rate, io::YamlSection::nonNegative());
	o.max_object_mb = static_cast<std::size_t>(params.integer(
	    "max_object_mb", static_cast<long>(o.max_object_mb), io::YamlSection::between(1, 1 << 20)));
	o.allow_truncated = params.boolean("allow_truncated", o.allow_truncated);
	o.progress = params.boolean("progress", o.progress);
	params.rejectUnknownKeys();
	o.keep_raw = options.write_estimates_rawlog;  // estimates.rawlog repeats objects as stored
	source_ = std::make_unique<pipeline::RawlogSource>(o);
}
}  // namespace skidloc

namespace skidloc::pipeline
{
std::vector<std::string> registeredSources()
{
	return io::registeredConcrete<skidloc::ConfigurableSource>();
}

std::shared_ptr<ConfigurableSource> createSource(const PipelineConfig& c, const PipelineOptions& o)
{
	if (!c.source)
		throw io::ConfigError(c.file +
		                      ": key 'source': missing (where the run's data comes "
		                      "from, e.g. {class_name: skidloc::RawlogSource, params: "
		                      "{path: X.rawlog}})");
	const auto& sc = *c.source;
	const auto* id = mrpt::rtti::findRegisteredClass(sc.class_name);
	if (!id || !id->derivedFrom(CLASS_ID(skidloc::ConfigurableSource)) || !id->ptrCreateObject)
	{
		throw io::ConfigError(
		    c.file + ": key 'source.class_name': '" + sc.class_name +
		    (id ? "' is not a concrete skidloc::ConfigurableSource"
		     : sc.class_name == "skidloc::DdsSource"
		         ? "' is not a registered source (libskidloc_dds registers it)"
		         : "' is not a registered source (load the library that defines it with "
		           "--plugins LIB.so or the entry's plugin:)") +
		    "; registered sources: " + io::registeredConcreteList<skidloc::ConfigurableSource>());
	}
	auto src = std::dynamic_pointer_cast<skidloc::ConfigurableSource>(id->createObject());
	io::YamlSection p(sc.params, c.file, "source.params");
	src->setUp(c, o, p);
	return src;
}
}  // namespace skidloc::pipeline
