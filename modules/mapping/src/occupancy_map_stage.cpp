#include <skidloc/io/tum_writer.h>
#include <skidloc/mapping/mapping_config.h>
#include <skidloc/mapping/occupancy_map_stage.h>
#include <skidloc/mapping/pose_history.h>
#include <skidloc/pipeline/pipeline_config.h>
#include <skidloc/pipeline/run.h>

IMPLEMENTS_MRPT_OBJECT(OccupancyMapStage, skidloc::ConfigurableStage, skidloc)

namespace skidloc
{
void OccupancyMapStage::setUp(const pipeline::StageContext& ctx, io::YamlSection& params)
{
	const auto& o = ctx.options;
	io::YamlSection section =
	    pipeline::builtinStageParams(params, ctx.config.mapping, ctx.config.file, "mapping");
	const mapping::MappingConfig mc = mapping::MappingConfig::fromYaml(section);
	if (!o.map || !mc.enabled) return;  // --no-map, `enabled: false`: a stage that does nothing
	mapper_ = std::make_unique<mapping::OccupancyMapper>(
	    mc, o.out_dir,
	    ctx.live ? mapping::OccupancyMapper::WhenBehind::Drop
	             : mapping::OccupancyMapper::WhenBehind::Wait);
	mapper_->stopOn(o.stop);
	if (o.static_pose)
		mapper_->useStaticPose();
	else if (!o.map_poses.empty())
	{
		mapping::PoseHistory h(-1);
		for (const auto& p : io::readTum(o.map_poses)) h.push(p);
		mapper_->usePoses(std::move(h));
	}
}

bool OccupancyMapStage::take(const mrpt::obs::CObservation::Ptr& obs)
{
	return mapper_ && mapper_->observe(obs);
}

void OccupancyMapStage::onEstimate(const estimation::EstimatorState& st,
                                   const pipeline::EstimateNotes&)
{
	if (mapper_) mapper_->onPose(pipeline::bodyPose(st));
}

void OccupancyMapStage::finish()
{
	if (mapper_) mapper_->finish();
}

void OccupancyMapStage::commit()
{
	if (mapper_) mapper_->commit();
}

void OccupancyMapStage::addToSummary(nlohmann::json& s) const
{
	if (!mapper_) return;
	s["mapping"] = mapper_->summary();
	for (const auto& w : mapper_->warnings()) s["warnings"].push_back(w);
}
}  // namespace skidloc
