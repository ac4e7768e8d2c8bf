#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/io/class_cast.h>

#include <mrpt/rtti/CObject.h>

#include <stdexcept>

IMPLEMENTS_VIRTUAL_MRPT_OBJECT(Estimator, mrpt::rtti::CObject, skidloc)

namespace skidloc::estimation
{
std::vector<std::string> registeredEstimators()
{
	return io::registeredConcrete<Estimator>();
}

std::shared_ptr<Estimator> createEstimator(const std::string& class_name)
{
	const auto* id = mrpt::rtti::findRegisteredClass(class_name);
	if (!id)
		throw std::runtime_error(
		    "estimator class '" + class_name +
		    "' is not registered (load the library that defines it with --plugins LIB.so; "
		    "registered estimators: " +
		    io::registeredConcreteList<Estimator>() + ")");
	if (!id->derivedFrom(CLASS_ID(Estimator)) || !id->ptrCreateObject)
		throw std::runtime_error("class '" + class_name +
		                         "' is registered but is not a concrete skidloc::Estimator");
	auto est = std::dynamic_pointer_cast<Estimator>(id->createObject());
	if (!est) throw std::runtime_error("cannot create estimator '" + class_name + "'");
	return est;
}

}  // namespace skidloc::estimation
