#pragma once
// dynamic_cast for MRPT classes through MRPT's own class identities. Every MRPT class has one
// TRuntimeClassId, linked to its base class's, so "is an X" is a walk of a few pointers up
// that chain. The compiler's dynamic_cast of the same object fails slowly when the class is
// not an X (the common case when an IMU reading is asked whether it is a sensory frame): across
// shared libraries it compares type names as strings. In a replay those failed casts had cost
// about 4 % of the estimator thread (perf, docs/results.md "Estimator speed").

#include <mrpt/rtti/CObject.h>

#include <memory>
#include <string>
#include <vector>

namespace skidloc::io
{
/** True when `o`'s class is T or derives from it (by MRPT's class chain). */
template <class T>
bool isA(const mrpt::rtti::CObject& o)
{
	const mrpt::rtti::TRuntimeClassId* const target = CLASS_ID(T);
	for (const mrpt::rtti::TRuntimeClassId* c = o.GetRuntimeClass(); c != nullptr;
	     c = c->getBaseClass ? c->getBaseClass() : nullptr)
		if (c == target) return true;
	return false;
}

/** `dynamic_cast<const T*>(&o)` for MRPT classes. */
template <class T>
const T* classCast(const mrpt::rtti::CObject& o)
{
	return isA<T>(o) ? static_cast<const T*>(&o) : nullptr;
}

/** `std::dynamic_pointer_cast<T>(p)` for MRPT classes. */
template <class T, class U>
std::shared_ptr<T> classPointerCast(const std::shared_ptr<U>& p)
{
	return p && isA<T>(*p) ? std::static_pointer_cast<T>(p) : nullptr;
}

/** The names of the classes registered with mrpt-rtti that derive from T and can be created
 *  (estimators, stages, sources: what a config may name), in registration order. */
template <class T>
std::vector<std::string> registeredConcrete()
{
	std::vector<std::string> names;
	for (const auto* c : mrpt::rtti::getAllRegisteredClassesChildrenOf(CLASS_ID(T)))
		if (c->ptrCreateObject) names.emplace_back(c->className);
	return names;
}

/** "a, b, c" of registeredConcrete<T>(), or "none": what an error lists as known. */
template <class T>
std::string registeredConcreteList()
{
	std::string known;
	for (const auto& n : registeredConcrete<T>()) known += (known.empty() ? "" : ", ") + n;
	return known.empty() ? "none" : known;
}
}  // namespace skidloc::io
