#pragma once
// The occupancy map as a stage of the run: skidloc::OccupancyMapStage, registered by this
// library (register.cpp) and created by class name from the default `pipeline:` list.

#include <skidloc/mapping/occupancy_mapper.h>
#include <skidloc/pipeline/source.h>

#include <memory>

namespace skidloc
{
/** The OctoMap of the range observations along the estimates (`mapping:` or its params):
 *  map.ot, map.bt, occupancy.csv. Off with --no-map or `enabled: false`. summary.json:
 *  mapping, and its warnings. */
class OccupancyMapStage : public ConfigurableStage,
                          public pipeline::ObservationFilter,
                          public pipeline::Sink
{
	DEFINE_MRPT_OBJECT(OccupancyMapStage, skidloc)
public:
	std::string name() const override { return "occupancy_map"; }
	void setUp(const pipeline::StageContext& ctx, io::YamlSection& params) override;
	bool idle() const override { return !mapper_; }
	/** Takes the range scans it maps. */
	bool take(const mrpt::obs::CObservation::Ptr& obs) override;
	void onEstimate(const estimation::EstimatorState& st, const pipeline::EstimateNotes&) override;
	void finish() override;
	void commit() override;
	void addToSummary(nlohmann::json& s) const override;

private:
	std::unique_ptr<mapping::OccupancyMapper> mapper_;  ///< null: not mapping
};
}  // namespace skidloc
