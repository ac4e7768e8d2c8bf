// `skidloc eval-map`: maps (map.bt / map.ot) + the simulator's world → precision and recall.

#include "eval_map_command.h"

#include "robot_option.h"
#include "signals.h"

#include <skidloc/mapping/map_quality.h>
#include <skidloc/sim/scenario.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace skidloc::app
{
namespace
{
struct EvalMapArgs
{
	std::vector<std::string> maps;
	std::string world, names;
	RobotChoice robot;
	double tolerance = -1;
	bool json = false, markdown = false;
};

int runEvalMap(const EvalMapArgs& a)
{
	const auto scenario = sim::Scenario::load(sim::Scenario::resolve(a.world), a.robot.load());
	std::vector<std::string> names;
	std::stringstream ns(a.names);
	for (std::string n; std::getline(ns, n, ',');) names.push_back(n);
	if (!names.empty() && names.size() != a.maps.size())
		throw std::runtime_error("--names gives " + std::to_string(names.size()) + " names for " +
		                         std::to_string(a.maps.size()) + " --map files");
	nlohmann::ordered_json out = nlohmann::ordered_json::array();
	for (std::size_t i = 0; i < a.maps.size(); ++i)
	{
		const auto q = mapping::evaluateMap(
		    a.maps[i],
		    [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
		    { return scenario.world.overlaps(lo, hi); },
		    a.tolerance);
		const std::string name =
		    i < names.size() ? names[i]
		                     : std::filesystem::path(a.maps[i]).parent_path().filename().string();
		out.push_back({{"name", name},
		               {"map", a.maps[i]},
		               {"resolution", q.resolution},
		               {"tolerance", q.tolerance},
		               {"occupied_voxels", q.occupied},
		               {"true_positive", q.true_positive},
		               {"precision", q.precision},
		               {"solid_observed", q.solid},
		               {"solid_occupied", q.solid_occupied},
		               {"recall", q.recall}});
		if (a.markdown)
			std::printf("| %s | %zu | %.3f | %.3f |\n", name.c_str(), q.occupied, q.precision,
			            q.recall);
		else if (!a.json)
			std::printf(
			    "%s: %zu occupied voxels, precision %.3f, recall %.3f (of %zu observed "
			    "solid voxels; tolerance %.3f m)\n",
			    name.c_str(), q.occupied, q.precision, q.recall, q.solid, q.tolerance);
	}
	if (a.json) std::cout << out.dump(2) << "\n";
	return 0;
}
}  // namespace

void addEvalMapCommand(CLI::App& app)
{
	auto a = std::make_shared<EvalMapArgs>();
	auto* cmd = app.add_subcommand(
	    "eval-map",
	    "Compare OctoMaps written by `skidloc replay` (map.bt or map.ot) with the world of the "
	    "simulator scenario that produced the data: precision (occupied voxels within the "
	    "tolerance of an obstacle or the ground) and recall (observed voxels inside an obstacle "
	    "that are occupied).");
	cmd->add_option("--map", a->maps, "Map file(s): OUT/map.bt or OUT/map.ot")
	    ->required()
	    ->check(CLI::ExistingFile);
	cmd->add_option("--world", a->world,
	                "Scenario name (config/scenarios/NAME.yaml) or file with the world")
	    ->required();
	cmd->add_option("--names", a->names, "Comma-separated names of the maps (default: folders)");
	cmd->add_option("--tolerance", a->tolerance,
	                "Distance from an obstacle within which an occupied voxel counts as right "
	                "[m] (default: half a voxel)");
	a->robot.addOptions(cmd);
	cmd->add_flag("--json", a->json, "Print a JSON array, one object per map");
	cmd->add_flag("--markdown", a->markdown,
	              "Print one Markdown table row per map: name, occupied voxels, precision, recall");
	cmd->callback([a]() { throw ExitCode{runEvalMap(*a)}; });
}
}  // namespace skidloc::app
