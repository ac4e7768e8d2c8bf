#pragma once
// The two-region μ–λ friction model of eq. (25), and the terrain materials built from it.

#include <map>
#include <string>

namespace skidloc::dynamics
{
/** Parameters of eq. (25): μ rises linearly with slope K up to λ_m (the stable region), then
 *  falls linearly to α·K·λ_m at λ = 1 (the unstable, sliding region). */
struct FrictionCurve
{
	double K = 8.0;         ///< wheel stiffness coefficient (slope of μ(λ) for λ < λ_m)
	double lambda_m = 0.1;  ///< slip of the friction peak μ_max = K λ_m
	double alpha = 0.7;     ///< μ(1)/μ_max, in [0, 1]

	/** μ(λ) of eq. (25), extended as an odd function (braking slip gives a braking force)
	 *  and held at μ(±1) for |λ| > 1 (docs/equations.md, "Friction"). */
	double mu(double lambda) const;
	double muMax() const { return K * lambda_m; }
	/** σ1(λ), σ2(λ) of eq. (25) for λ ≥ 0. */
	double sigma1(double lambda) const;
	double sigma2(double lambda) const;
};

/** A ground material: longitudinal friction (25), a lateral friction curve of the same
 *  two-region shape in the lateral slip β = v_y/(rω), and rolling resistance. */
struct TerrainMaterial
{
	std::string name = "concrete";
	FrictionCurve longitudinal{8.0, 0.1, 0.7};
	FrictionCurve lateral{1.0, 0.8, 0.8};
	double rolling_resistance = 0.02;  ///< c_rr: F = −c_rr N along the wheel's motion
};

/** The built-in materials concrete, sand, grass and gravel (docs/simulator.md, "Terrain
 *  materials"), by name. */
const std::map<std::string, TerrainMaterial>& builtinMaterials();

}  // namespace skidloc::dynamics
