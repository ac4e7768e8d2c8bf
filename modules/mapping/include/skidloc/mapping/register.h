#pragma once
// The MRPT classes of libskidloc_mapping: skidloc::OccupancyMapStage, the default `pipeline:`'s
// occupancy map.

namespace skidloc::mapping
{
/** Registers them with mrpt-rtti. Loading the library does it already; a program that links
 *  skidloc::mapping only for the stage (it calls nothing else of it) calls this once, so that
 *  the linker keeps the library (as MRPT's own registerAllClasses_mrpt_*()). */
void registerClasses();
}  // namespace skidloc::mapping
