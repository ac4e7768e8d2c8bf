#pragma once
// The simulator's ground-truth files: X.gt.tum (vision-like positions), X.truth.csv (true
// slips, S, γ, terrain) and X.slides.json (true sliding intervals).

#include <skidloc/dynamics/robot_dynamics.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/sim/scenario.h>

#include <array>
#include <optional>
#include <vector>

namespace skidloc::sim
{
struct SimOutputs;
struct SimStats;

struct SlideInterval
{
	double start = 0, end = 0;                     ///< [s] since the epoch
	std::array<bool, dynamics::kWheels> wheels{};  ///< which wheels slid
	std::vector<std::string> materials;            ///< under the sliding wheels
};

class TruthWriter
{
public:
	TruthWriter(const SimOutputs& out, const Scenario& sc, const io::RobotConfig& robot,
	            unsigned long seed);

	/** Every dynamics step: tracks sliding. */
	void step(double t, const dynamics::PlanarState& s, const dynamics::DynamicsOutput& d,
	          double wl, double wr,
	          const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground,
	          double dt);
	/** At the IMU rate: one truth.csv row. */
	void imuSample(double t, const dynamics::PlanarState& s, const dynamics::DynamicsOutput& d,
	               double wl, double wr);
	/** At the ground-truth rate: one quantised TUM pose. */
	void groundTruth(double t, const dynamics::PlanarState& s);
	/** Writes slides.json and commits all three files. */
	void finish(SimStats& stats);

	const std::vector<SlideInterval>& slides() const { return slides_; }

private:
	const Scenario& sc_;
	io::RobotConfig robot_;
	unsigned long seed_;
	io::AtomicFile gt_, csv_, slides_file_;
	std::array<std::string, dynamics::kWheels> materials_;
	std::optional<SlideInterval> open_;
	std::vector<SlideInterval> slides_;
	double last_t_ = 0, sliding_time_ = 0;
};
}  // namespace skidloc::sim
