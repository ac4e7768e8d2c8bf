#pragma once
// A simulation scenario (config/scenarios/*.yaml): wheel-speed commands over time, terrain,
// world and sensor models.

#include <skidloc/io/robot_config.h>
#include <skidloc/sim/kinematic_icr.h>
#include <skidloc/sim/mismatch.h>
#include <skidloc/sim/sensor_models.h>
#include <skidloc/sim/terrain_map.h>
#include <skidloc/sim/world.h>

#include <string>
#include <vector>

namespace skidloc::sim
{
/** A wheel-speed keyframe; commands are linear between keyframes, held after the last. */
struct CommandKeyframe
{
	double t = 0;                     ///< [s] from the start
	double omega_l = 0, omega_r = 0;  ///< [rad/s]
};

/** Random piecewise-constant drive, drawn from the run's seed. */
struct RandomDrive
{
	double segment = 3.0;               ///< duration of each command [s]
	double ramp = 0.5;                  ///< transition time between commands [s]
	double min_rpm = 20, max_rpm = 90;  ///< per side [rpm]
	double max_difference_rpm = 50;     ///< |left − right| [rpm]
	double standstill = 0;              ///< time at rest before the first command [s]
};

struct Scenario
{
	std::string name;
	std::string file;                                ///< where it was loaded from
	double duration = 0;                             ///< [s]
	double dynamics_rate = 1000;                     ///< integration rate [Hz]
	double start_x = 0, start_y = 0, start_yaw = 0;  ///< [m, m, rad]
	std::vector<CommandKeyframe> commands;
	bool random = false;
	RandomDrive random_drive;
	TerrainMap terrain;
	World world;
	SensorSuite sensors;
	double slide_merge_gap = 0.5;  ///< true slides closer than this [s] are merged
	/** What moves the robot: the tyre-force dynamics of modules/dynamics (`dynamics`, the
	 *  default) or the kinematic ICR model (`kinematic_icr`), a truth the filter's model is
	 *  not. */
	enum class Model
	{
		dynamics,
		kinematic_icr
	} model = Model::dynamics;
	KinematicIcrParams kinematic_icr;
	Mismatch mismatch;

	/** Loads and validates a scenario file; wheel speeds are checked against the robot's
	 *  max_wheel_speed. Throws io::ConfigError naming the file and key. */
	static Scenario load(const std::string& file, const io::RobotConfig& robot);

	/** Resolves NAME to config/scenarios/NAME.yaml of the data folder (io::findDataFile), or
	 *  returns a path. */
	static std::string resolve(const std::string& name_or_file);

	/** Commanded wheel speeds at time t [s] (keyframes, or the random drive for `seed`). */
	void prepare(unsigned long seed);
	std::pair<double, double> commandAt(double t) const;
};

}  // namespace skidloc::sim
