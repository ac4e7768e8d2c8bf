#pragma once
// Creating estimators by their registered mrpt-rtti class name.

#include <skidloc/estimation/estimator.h>

#include <memory>
#include <string>

namespace skidloc::estimation
{
/** classFactory() plus a checked cast. Throws std::runtime_error when the class is not
 *  registered (hint: --plugins) or is not a skidloc::Estimator. */
std::shared_ptr<Estimator> createEstimator(const std::string& class_name);

/** Names of every registered class derived from skidloc::Estimator. */
std::vector<std::string> registeredEstimators();

}  // namespace skidloc::estimation
