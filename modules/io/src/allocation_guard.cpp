// The allocation guard: replaces operator new (allocation_guard_aligned.cpp interposes
// aligned_alloc) so that each allocation is charged to its thread's io::AllocationBudget.
// Linked into programs, not into libraries: a replacement operator new belongs to the program.

#include <skidloc/io/allocation_budget.h>

#include <cstdlib>
#include <new>

void* operator new(std::size_t n)
{
	skidloc::io::AllocationBudget::charge(n);
	for (;;)
	{
		if (void* p = std::malloc(n ? n : 1)) return p;
		std::new_handler h = std::get_new_handler();
		if (!h) throw std::bad_alloc();
		h();
	}
}

void* operator new[](std::size_t n)
{
	return ::operator new(n);
}
