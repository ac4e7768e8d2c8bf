#include <skidloc/dynamics/friction.h>

#include <algorithm>
#include <cmath>

namespace skidloc::dynamics
{
double FrictionCurve::sigma1(double l) const
{
	return l < lambda_m ? 0.0 : (1.0 - alpha * lambda_m) / (1.0 - lambda_m) * lambda_m;
}

double FrictionCurve::sigma2(double l) const
{
	return l < lambda_m ? 1.0 : -(1.0 - alpha) / (1.0 - lambda_m) * lambda_m;
}

double FrictionCurve::mu(double lambda) const
{
	const double a = std::min(std::abs(lambda), 1.0);
	const double m = K * (sigma1(a) + sigma2(a) * a);  // eq. (25) with sgn(λ)λ = |λ|
	return lambda < 0 ? -m : m;
}

const std::map<std::string, TerrainMaterial>& builtinMaterials()
{
	// One table for the whole program: callers may keep references into it (a map returned by
	// value had left `const auto& m = builtinMaterials().at(..)` dangling: AddressSanitizer).
	static const std::map<std::string, TerrainMaterial> table = []
	{
		// {name, longitudinal (K, λ_m, α), lateral (K_y, β_m, α_y), rolling resistance}.
		// Chosen so that S on concrete falls in the paper's range and sand makes the robot slide
		// (docs/simulator.md, "Terrain materials").
		std::map<std::string, TerrainMaterial> m;
		m["concrete"] = {"concrete", FrictionCurve{8.0, 0.10, 0.7}, FrictionCurve{1.0, 0.70, 0.8},
		                 0.02};
		m["sand"] = {"sand", FrictionCurve{3.0, 0.12, 0.5}, FrictionCurve{0.3, 0.25, 0.4}, 0.12};
		m["grass"] = {"grass", FrictionCurve{5.0, 0.12, 0.6}, FrictionCurve{0.7, 0.60, 0.7}, 0.06};
		m["gravel"] = {"gravel", FrictionCurve{6.0, 0.15, 0.6}, FrictionCurve{0.8, 0.60, 0.7},
		               0.05};
		return m;
	}();
	return table;
}

}  // namespace skidloc::dynamics
