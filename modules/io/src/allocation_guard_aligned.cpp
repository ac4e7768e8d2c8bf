// The allocation guard's aligned_alloc (allocation_guard.cpp has operator new). MRPT's aligned
// vectors (point clouds) allocate through it and do not check for null, so past a budget it
// throws std::bad_alloc. It is declared here, not through <cstdlib>: glibc declares it
// noexcept, and clang would then turn the exception into std::terminate.

#include <skidloc/io/allocation_budget.h>

#include <cstddef>

extern "C" int posix_memalign(void** out, std::size_t alignment, std::size_t n);

extern "C" void* aligned_alloc(std::size_t alignment, std::size_t n)
{
	skidloc::io::AllocationBudget::charge(n);
	if (alignment < sizeof(void*)) alignment = sizeof(void*);
	void* p = nullptr;
	return posix_memalign(&p, alignment, n) == 0 ? p : nullptr;
}
