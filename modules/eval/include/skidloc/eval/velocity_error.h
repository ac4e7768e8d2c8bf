#pragma once
// The velocity-error analysis of paper §III-C: the body-frame velocity error that the yaw
// error alone predicts through (23)–(24), beside the real error (Fig. 4(c)).

#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/io/csv_table.h>

#include <string>
#include <vector>

namespace skidloc::eval
{
/** Which approximations of (20)–(24) the prediction makes (docs/equations.md, "Velocity-error
 *  prediction (20)–(24)"). The default is the derived form with every correction; printed()
 *  is the paper's form (with e_v(k−1|k−1) in (23), which the printed index would drop). */
struct VelocityErrorModel
{
	double yaw_sign = +1.0;      ///< sign of the yaw term of (23): +1 derived, −1 as printed
	bool exact_rotation = true;  ///< (R(Δψ) − I) instead of the first-order ∂C/∂ψ·Δψ
	bool frame_rotation = true;  ///< keep −ΔT ψ̇ ẑ × e_v: the body frame turns between steps
	bool sequential = true;      ///< scalar updates in the filter's order (z, x, y), not one W2
	/** Propagate with ψ̂(k−1|k−1) and a_B(k−1), the values the filter's step k used, and
	 *  correct with the pre-update ψ̂(k|k−1) ≈ ψ̂(k−1|k−1) + ΔT ψ̇̂(k−1); otherwise the updated
	 *  ψ̂(k|k) and a_B(k) of row k, as the paper's indices read. */
	bool pre_update = true;

	/** (23)–(24) as printed: minus sign, linearised, no frame rotation, stacked gains, row k. */
	static VelocityErrorModel printed();
	/** "derived" (the default), "printed", or "printed+" followed by a comma-separated list of
	 *  the corrections to apply on top of the printed form: sign, exact, rotation, sequential,
	 *  pre_update. Throws std::invalid_argument naming a bad word. */
	static VelocityErrorModel parse(const std::string& spec);
};

/** Which velocity error is predicted and compared. */
enum class VelocityErrorFrame
{
	/** The paper's e_v := C_B0(ψ)ᵀ (V_I − V̂_I): the inertial velocity error in the true body
	 *  axes, with V̂_I = C_B0(ψ̂) v̂_B. */
	inertial,
	/** v_B − v̂_B, each body velocity in its own frame (what the pseudo-measurements see):
	 *  e_v plus the frame term (I − R(Δψ)) v̂_B ≈ Δψ (v_By, −v_Bx, 0), to first order. */
	body,
};
/** "inertial" or "body"; throws std::invalid_argument otherwise. */
VelocityErrorFrame parseVelocityErrorFrame(const std::string& name);

struct VelocityErrorSeries
{
	std::vector<double> t;                        ///< [s]
	std::vector<double> pred_x, pred_y;           ///< predicted error in B [m/s]
	std::vector<double> real_x, real_y;           ///< true minus estimated, in B [m/s]
	ErrorStats real, predicted, difference;       ///< of the horizontal norms
	double correlation_x = 0, correlation_y = 0;  ///< Pearson's r of predicted and real [–]

	/** Writes t, pred_x, pred_y, real_x, real_y as CSV with a header. */
	void writeCsv(const std::string& path) const;
};

/** Runs (23)–(24) over the rows of states.csv (which carry G = C_B0ᵀ W2, a_B, ΔT, ψ̂ and ψ̇̂)
 *  with the yaw error Δψ = ψ_true − ψ̂ from the truth CSV at the same times, and the real
 *  error of the velocity of G in `frame`. Throws io::InputError when a file lacks the needed
 *  columns. */
VelocityErrorSeries predictVelocityErrors(const io::CsvTable& states, const io::CsvTable& truth,
                                          const VelocityErrorModel& model = {},
                                          VelocityErrorFrame frame = VelocityErrorFrame::inertial);
/** The same, reading the two files. */
VelocityErrorSeries predictVelocityErrors(const std::string& states_csv,
                                          const std::string& truth_csv,
                                          const VelocityErrorModel& model = {},
                                          VelocityErrorFrame frame = VelocityErrorFrame::inertial);

/** Pearson's correlation coefficient of two equally long series (0 if either is constant). */
double correlation(const std::vector<double>& a, const std::vector<double>& b);
}  // namespace skidloc::eval
