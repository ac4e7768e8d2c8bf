#pragma once
// libskidloc_mrpt registers its classes with mrpt-rtti when it is loaded (MRPT_INITIALIZER).
// A program linking the library calls this too, so Debian's --as-needed linking keeps it.

namespace skidloc
{
/** Registers every class exported by libskidloc_mrpt (idempotent). */
void registerAllClasses_skidloc_mrpt();
}  // namespace skidloc
