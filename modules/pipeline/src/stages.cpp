// Stages created by class name from a config's `pipeline:` and `stages:` lists; the built-in
// ones of this library are in builtin_stages.h (registered by register.cpp), the occupancy
// map is modules/mapping's, the DDS publisher modules/dds's.

#include <skidloc/io/class_cast.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/builtin_stages.h>
#include <skidloc/pipeline/stage_list.h>

IMPLEMENTS_VIRTUAL_MRPT_OBJECT(ConfigurableStage, mrpt::rtti::CObject, skidloc)

namespace skidloc
{
const std::string& pipeline::StageContext::outDir() const
{
	return options.out_dir;
}

void ConfigurableStage::setUp(const pipeline::StageContext&, io::YamlSection& params)
{
	params.rejectUnknownKeys();
}

}  // namespace skidloc

IMPLEMENTS_MRPT_OBJECT(SlideMonitorStage, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(EstimateFilesStage, skidloc::ConfigurableStage, skidloc)
IMPLEMENTS_MRPT_OBJECT(AlertFileStage, skidloc::ConfigurableStage, skidloc)

namespace skidloc::pipeline
{
io::YamlSection builtinStageParams(io::YamlSection& params, const mrpt::containers::yaml& section,
                                   const std::string& file, const std::string& key)
{
	const bool in_section = section.isMap() && !section.asMap().empty();
	if (params.empty()) return io::YamlSection(section, file, key);
	if (in_section)
		throw io::ConfigError(params.file() + ": key '" + params.path() +
		                      "': the parameters are also given in `" + key +
		                      ":`: give them in one place");
	return params;
}

std::vector<std::string> registeredStages()
{
	return io::registeredConcrete<skidloc::ConfigurableStage>();
}

std::shared_ptr<Stage> createStage(const StageContext& ctx, const StageConfig& sc)
{
	const auto* id = mrpt::rtti::findRegisteredClass(sc.class_name);
	if (!id || !id->derivedFrom(CLASS_ID(skidloc::ConfigurableStage)) || !id->ptrCreateObject)
	{
		// skidloc's own stages of other libraries: which one registers it.
		const char* library = sc.class_name == "skidloc::OccupancyMapStage"
		                          ? "link skidloc::mapping and call "
		                            "skidloc::mapping::registerClasses() (skidloc/mapping/"
		                            "register.h), or leave it out of `pipeline:`"
		                      : sc.class_name == "skidloc::DdsPublisher"
		                          ? "link skidloc::dds"
		                          : "load the library that defines it with --plugins LIB.so";
		throw io::ConfigError(
		    ctx.config.file + ": key '" + sc.path + ".class_name': '" + sc.class_name +
		    (id ? "' is not a concrete skidloc::ConfigurableStage"
		        : "' is not a registered stage (" + std::string(library) + ")") +
		    "; registered stages: " + io::registeredConcreteList<skidloc::ConfigurableStage>());
	}
	auto st = std::dynamic_pointer_cast<skidloc::ConfigurableStage>(id->createObject());
	if (!StageList::playsARole(*st))
		throw io::ConfigError(ctx.config.file + ": key '" + sc.path + ".class_name': '" +
		                      sc.class_name +
		                      "' is none of pipeline::ObservationFilter, EstimateMonitor, Sink");
	io::YamlSection p(sc.params, ctx.config.file, sc.path + ".params");
	st->setUp(ctx, p);
	return st;
}

}  // namespace skidloc::pipeline
