// An estimator defined outside skidloc, as another team would ship it: a shared library that
// registers a skidloc::Estimator subclass, loaded with `skidloc replay --plugins`.
// It reports a pose moving along x at a fixed speed, so a test can recognise its output.

#include <skidloc/estimation/estimator.h>

#include <mrpt/core/initializer.h>

namespace acme
{
class ConstantVelocity : public skidloc::Estimator
{
	DEFINE_MRPT_OBJECT(ConstantVelocity, acme)

public:
	void initialize(const skidloc::io::RobotConfig&, skidloc::io::YamlSection& p) override
	{
		speed_ = p.number("speed", 1.0, {});
		p.rejectUnknownKeys();
	}
	bool onWheelSpeeds(const skidloc::estimation::WheelSpeedSample& s) override
	{
		return advance(s.t);
	}
	bool onOdometryIncrement(const skidloc::estimation::OdometryIncrementSample& s) override
	{
		return advance(s.t);
	}
	skidloc::estimation::EstimatorState state() const override
	{
		skidloc::estimation::EstimatorState st;
		st.t = t_;
		st.position.x() = x_;
		return st;
	}

private:
	double speed_ = 1.0, t_ = -1, x_ = 0;
	bool advance(double t)
	{
		if (t_ >= 0) x_ += speed_ * (t - t_);
		t_ = t;
		return true;
	}
};
}  // namespace acme

IMPLEMENTS_MRPT_OBJECT(ConstantVelocity, skidloc::Estimator, acme)

MRPT_INITIALIZER(register_acme_estimators)
{
	mrpt::rtti::registerClass(CLASS_ID(acme::ConstantVelocity));
}
