// The MRPT classes of libskidloc_dds, registered when the library is loaded: the DDS
// publisher stage and the DDS source of a config's entries.

#include <skidloc/dds/configurable_dds.h>

#include <mrpt/core/initializer.h>

MRPT_INITIALIZER(skidloc_dds_register)
{
	mrpt::rtti::registerClass(CLASS_ID(skidloc::DdsPublisher));
	mrpt::rtti::registerClass(CLASS_ID(skidloc::DdsSource));
}
