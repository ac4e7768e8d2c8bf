#pragma once
// A bound on what one thread may allocate for a while, e.g. while one rawlog object is
// deserialised: MRPT sizes its vectors and strings from counts read from the file, so a corrupt
// count would otherwise allocate (and zero) gigabytes before the read fails.
//
// The bound is enforced by the allocation guard (the skidloc::allocation_guard object library,
// linked into each program: operator new and aligned_alloc charge the budget of their thread);
// in a program without it a budget has no effect.

#include <cstddef>

namespace skidloc::io
{
class AllocationBudget
{
public:
	/** A budget of `bytes` for this thread until destroyed (budgets nest: the inner one
	 *  applies). */
	explicit AllocationBudget(std::size_t bytes);
	~AllocationBudget();
	AllocationBudget(const AllocationBudget&) = delete;
	AllocationBudget& operator=(const AllocationBudget&) = delete;

	/** Whether an allocation was refused. Once refused, the budget no longer applies, so that
	 *  unwinding and error handling may allocate. */
	bool exceeded() const { return exceeded_; }

	/** For the allocation guard: charges `bytes` to this thread's budget, if any; throws
	 *  std::bad_alloc past it. */
	static void charge(std::size_t bytes)
	{
		if (current_) current_->take(bytes);
	}

private:
	std::size_t left_;
	bool exceeded_ = false;
	AllocationBudget* outer_;
	static thread_local AllocationBudget* current_;

	void take(std::size_t bytes);
};
}  // namespace skidloc::io
