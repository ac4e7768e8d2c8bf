#include <skidloc/io/allocation_budget.h>

#include <new>

namespace skidloc::io
{
thread_local AllocationBudget* AllocationBudget::current_ = nullptr;

AllocationBudget::AllocationBudget(std::size_t bytes) : left_(bytes), outer_(current_)
{
	current_ = this;
}

AllocationBudget::~AllocationBudget()
{
	current_ = outer_;
}

void AllocationBudget::take(std::size_t bytes)
{
	if (exceeded_) return;
	if (bytes > left_)
	{
		exceeded_ = true;
		throw std::bad_alloc();
	}
	left_ -= bytes;
}
}  // namespace skidloc::io
