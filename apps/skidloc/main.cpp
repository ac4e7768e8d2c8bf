// skidloc: one program, one subcommand per job. Thin: parse, build, run, catch once here.

#include "calibrate_command.h"
#include "dds_commands.h"
#include "eval_command.h"
#include "eval_map_command.h"
#include "fit_command.h"
#include "geometry_command.h"
#include "import_command.h"
#include "label_slides_command.h"
#include "replay_command.h"
#include "run_command.h"
#include "signals.h"
#include "sim_command.h"
#include "stability_command.h"

#include <skidloc/io/errors.h>
#include <skidloc/mapping/register.h>

#include <CLI/CLI.hpp>
#include <iostream>

#ifndef SKIDLOC_VERSION
#define SKIDLOC_VERSION "unknown"
#endif

int main(int argc, char** argv)
{
	using namespace skidloc;
	mapping::registerClasses();  // the default `pipeline:`'s occupancy map stage
	CLI::App app{
	    "skidloc: localization, slip estimation and slide alerts for skid-steered robots\n"
	    "(after Wang et al., \"Modeling and Motion Stability Analysis of Skid-Steered "
	    "Mobile Robots\")"};
	app.set_version_flag("--version", std::string("skidloc ") + SKIDLOC_VERSION);
	app.require_subcommand(1);
	app::addReplayCommand(app);
	app::addRunCommand(app);
	app::addSimCommand(app);
	app::addStabilityCommand(app);
	app::addFitCommand(app);
	app::addCalibrateCommand(app);
	app::addEvalCommand(app);
	app::addEvalMapCommand(app);
	app::addPlayCommand(app);
	app::addLiveCommand(app);
	app::addEchoCommand(app);
	app::addImportCommand(app);
	app::addGeometryCommand(app);
	app::addLabelSlidesCommand(app);
	app::installStopHandlers();

	try
	{
		app.parse(argc, argv);
	}
	catch (const app::ExitCode& e)
	{
		return e.code;
	}
	catch (const CLI::ParseError& e)
	{
		return app.exit(e);
	}
	catch (const std::exception& e)
	{
		std::cerr << "skidloc: error: " << io::oneLine(e) << "\n";
		return 1;
	}
	return 0;
}
