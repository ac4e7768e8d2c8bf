// The MRPT classes of libskidloc_pipeline, registered when the library is loaded: the stage
// and source interfaces a config's entries are created as, the built-in stages of the default
// `pipeline:` and the rawlog source.

#include <skidloc/pipeline/builtin_stages.h>
#include <skidloc/pipeline/configurable_source.h>

#include <mrpt/core/initializer.h>

MRPT_INITIALIZER(skidloc_pipeline_register)
{
	mrpt::rtti::registerClass(CLASS_ID(skidloc::ConfigurableStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::SlideMonitorStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::EstimateFilesStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::AlertFileStage));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::ConfigurableSource));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::RawlogSource));
}
