#pragma once
// The files of one replay run for `eval --runs`: the replay output folder and, beside the
// rawlog its summary.json names, the simulator's ground truth.

#include <string>

namespace skidloc::eval
{
struct RunFiles
{
	std::string dir;          ///< replay output folder
	std::string rawlog;       ///< as named in DIR/summary.json, resolved
	std::string trajectory;   ///< DIR/trajectory.tum
	std::string states;       ///< DIR/states.csv, "" if absent
	std::string alerts;       ///< DIR/alerts.jsonl, "" if absent
	std::string gt_tum;       ///< X.gt.tum beside X.rawlog
	std::string truth_csv;    ///< X.truth.csv, "" if absent
	std::string slides_json;  ///< X.slides.json, "" if absent

	/** Throws io::InputError naming `dir` when DIR/summary.json is missing or names no rawlog,
	 *  or when DIR/trajectory.tum or the X.gt.tum beside that rawlog is missing. A relative
	 *  rawlog path is taken from the working directory, else from `dir`. */
	static RunFiles locate(const std::string& dir);
};
}  // namespace skidloc::eval
