// The allocation guard: replaces operator new and interposes aligned_alloc (MRPT's aligned
// vectors, e.g. point clouds, allocate through it and do not check for null) so that each
// allocation is charged to its thread's io::AllocationBudget. Linked into programs, not into
// libraries: a replacement operator new belongs to the program.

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

extern "C" void* aligned_alloc(std::size_t alignment, std::size_t n)
{
	skidloc::io::AllocationBudget::charge(n);  // throws past a budget instead of returning null
	if (alignment < sizeof(void*)) alignment = sizeof(void*);
	void* p = nullptr;
	return posix_memalign(&p, alignment, n) == 0 ? p : nullptr;
}
