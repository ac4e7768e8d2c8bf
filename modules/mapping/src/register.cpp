// The MRPT classes of libskidloc_mapping, registered when the library is loaded.

#include <skidloc/mapping/occupancy_map_stage.h>
#include <skidloc/mapping/register.h>

#include <mrpt/core/initializer.h>

namespace skidloc::mapping
{
void registerClasses()
{
	mrpt::rtti::registerClass(CLASS_ID(skidloc::OccupancyMapStage));
}
}  // namespace skidloc::mapping

MRPT_INITIALIZER(skidloc_mapping_register)
{
	skidloc::mapping::registerClasses();
}
