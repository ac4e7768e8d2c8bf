// A pipeline stage defined outside skidloc, as another team would ship it: a shared library
// that registers a skidloc::ConfigurableStage, listed in a config's `stages:` and loaded with
// `--plugins`. It writes the number of estimates and alerts it was fed into `file` (in the
// output folder) when the run finishes, and throws at estimate `fail_at` (0: never).

#include <skidloc/pipeline/stage.h>

#include <mrpt/core/initializer.h>

#include <fstream>
#include <stdexcept>

namespace acme
{
class EstimateCounter : public skidloc::ConfigurableStage, public skidloc::pipeline::Sink
{
	DEFINE_MRPT_OBJECT(EstimateCounter, acme)

public:
	std::string name() const override { return "acme::EstimateCounter"; }
	void setUp(const skidloc::pipeline::StageContext& ctx, skidloc::io::YamlSection& p) override
	{
		file_ = ctx.outDir() + "/" + p.string("file", "count.txt");
		fail_at_ = static_cast<std::size_t>(p.integer("fail_at", 0, {}));
		p.rejectUnknownKeys();
	}
	void onEstimate(const skidloc::estimation::EstimatorState&,
	                const skidloc::pipeline::EstimateNotes&) override
	{
		if (++estimates_ == fail_at_) throw std::runtime_error("the counter overflowed");
	}
	void onAlert(const skidloc::pipeline::AlertEvent&) override { ++alerts_; }
	void finish() override { std::ofstream(file_) << estimates_ << " " << alerts_ << "\n"; }
	void addToSummary(nlohmann::json& s) const override
	{
		s["acme_counter"] = {{"estimates", estimates_}};
	}

private:
	std::string file_;
	std::size_t fail_at_ = 0, estimates_ = 0, alerts_ = 0;
};
}  // namespace acme

IMPLEMENTS_MRPT_OBJECT(EstimateCounter, skidloc::ConfigurableStage, acme)

MRPT_INITIALIZER(register_acme_stage)
{
	mrpt::rtti::registerClass(CLASS_ID(acme::EstimateCounter));
}
