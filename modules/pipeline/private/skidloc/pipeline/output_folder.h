#pragma once
// A run's output folder: made before anything is opened in it (its error comes first), and
// which of the built-in stages' files an earlier run left there.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <sys/types.h>

namespace skidloc::pipeline
{
/** Creates `dir` and its parents; returns it. Throws std::runtime_error naming it. */
std::string prepareOutputFolder(const std::string& dir);

/** The built-in stages' output files (trajectory.tum, states.csv, estimates.rawlog,
 *  alerts.jsonl, map.ot, map.bt, occupancy.csv) that `dir` holds when a run starts, by file
 *  identity (device, inode). Every output a run commits is a new file renamed onto its name,
 *  so one that is still the same file afterwards is an earlier run's. */
class EarlierOutputs
{
public:
	explicit EarlierOutputs(std::string dir);
	/** One warning per such file still there after the run: left because this run's pipeline
	 *  has no stage for it (or --no-map). Said, not deleted: they are not this run's to
	 *  remove. */
	std::vector<std::string> notRewritten() const;

private:
	using Identity = std::optional<std::pair<dev_t, ino_t>>;
	static std::vector<Identity> identities(const std::string& dir);
	std::string dir_;
	std::vector<Identity> before_;
};

}  // namespace skidloc::pipeline
