#include <skidloc/io/number_format.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/pipeline/replay_outputs.h>
#include <skidloc/pipeline/source.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace skidloc::pipeline
{
namespace
{
constexpr std::size_t kBatch = 256;          // jobs handed over at once
constexpr std::size_t kBatchesInFlight = 4;  // the writer's queue, bounded

constexpr char kStatesCsvHeader[] =
    "t,x,y,z,roll,pitch,yaw,v_x,v_y,v_z,yaw_rate,var_x,var_y,var_yaw,slip_l,slip_r,gamma,"
    "s_hat,s_measured,innovation_x,innovation_y,innovation_z,slide,g_00,g_01,g_02,g_10,g_11,"
    "g_12,g_20,g_21,g_22,a_x,a_y,dt,cov_xy,cov_x_yaw,cov_y_yaw,b_ax,b_ay,b_az,b_gx,b_gy,b_gz,"
    "s0,s1,wheel_scale,s0_std,s1_std,wheel_scale_std,effective_track_width,"
    "effective_track_width_std\n";

constexpr std::size_t columnsOf(const char* header)
{
	std::size_t n = 1;
	for (; *header; ++header) n += *header == ',';
	return n;
}
constexpr std::size_t kStatesCsvColumns = columnsOf(kStatesCsvHeader);
}  // namespace

void ReplayOutputs::Batch::reserve()
{
	inputs.reserve(kBatch);
	raw.reserve(kBatch);
	estimates.reserve(kBatch);
	inputs_before.reserve(kBatch);
}

const char* ReplayOutputs::statesCsvHeader()
{
	return kStatesCsvHeader;
}

ReplayOutputs::ReplayOutputs(const std::string& dir, bool with_rawlog)
    : tum_(dir + "/trajectory.tum"),
      csv_(dir + "/states.csv", false, io::AtomicFile::kPerSampleBuffer)
{
	batch_.reserve();
	csv_.stream() << statesCsvHeader();
	if (with_rawlog)
	{
		// Uncompressed: estimates.rawlog repeats the input, and compressing it again would
		// cost several times the whole estimation (docs/results.md). MRPT reads both forms.
		rawlog_ = std::make_unique<io::AtomicFile>(dir + "/estimates.rawlog", true,
		                                           io::AtomicFile::kPerSampleBuffer);
		archive_ =
		    std::make_unique<mrpt::serialization::CArchiveStreamBase<io::ByteSink>>(rawlog_block_);
	}
}

ReplayOutputs::~ReplayOutputs() = default;  // an unfinished run: the writer is cancelled

void ReplayOutputs::input(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw)
{
	if (!archive_) return;
	if (raw)
	{
		auto& blocks = batch_.blocks;
		if (blocks.empty() || blocks.back() != raw.block) blocks.push_back(raw.block);
		batch_.inputs.emplace_back();
		batch_.raw.push_back({blocks.size() - 1, raw.begin, raw.end});
	}
	else
	{
		batch_.inputs.push_back(obj);
		batch_.raw.emplace_back();
	}
	if (batch_.size() >= kBatch) handOver();
}

void ReplayOutputs::estimate(const estimation::EstimatorState& st, bool slide)
{
	++estimates_;
	batch_.estimates.push_back({st, slide});
	batch_.inputs_before.push_back(batch_.inputs.size());
	if (batch_.size() >= kBatch) handOver();
}

void ReplayOutputs::handOver()
{
	if (!batch_.size()) return;
	if (!writer_)
		writer_ = std::make_unique<io::ChannelWorker<Batch>>(
		    "skidloc-write", kBatchesInFlight, io::WhenFull::Wait,
		    [this](Batch& jobs) { writeBatch(jobs); });
	writer_->push(std::move(batch_));  // refused after a write error, which commit() throws
	if (!spare_.tryPop(batch_))
	{
		batch_ = {};
		batch_.reserve();
	}
}

void ReplayOutputs::writeBatch(Batch& jobs)
{
	write(jobs);
	if (rawlog_)
	{
		rawlog_->stream().write(rawlog_block_.data(),
		                        static_cast<std::streamsize>(rawlog_block_.size()));
		rawlog_block_.clear();
	}
	if (recycler_) recycler_->put(jobs.inputs);
	jobs.clear();  // releases the input objects written (unless recycled)
	if (jobs.estimates.capacity() || jobs.inputs.capacity()) spare_.push(std::move(jobs));
}

void ReplayOutputs::write(const Batch& b)
{
	std::size_t in = 0;
	const auto inputsUpTo = [&](std::size_t n)
	{
		if (!archive_) return;
		for (; in < n; ++in)
		{
			const RawSpan& r = b.raw[in];
			if (r.block == RawSpan::kSerialise)
				*archive_ << *b.inputs[in];
			else
				rawlog_block_.Write(b.blocks[r.block]->data() + r.begin, r.end - r.begin);
		}
	};
	for (std::size_t k = 0; k < b.estimates.size(); ++k)
	{
		inputsUpTo(b.inputs_before[k]);
		writeEstimate(b.estimates[k].st, b.estimates[k].slide);
	}
	inputsUpTo(b.inputs.size());
}

io::StampedPose bodyPose(const estimation::EstimatorState& st)
{
	io::StampedPose p;
	p.t = st.t;
	p.position = st.position;
	p.orientation = Eigen::AngleAxisd(st.euler.z(), Eigen::Vector3d::UnitZ()) *
	                Eigen::AngleAxisd(st.euler.y(), Eigen::Vector3d::UnitY()) *
	                Eigen::AngleAxisd(st.euler.x(), Eigen::Vector3d::UnitX());
	return p;
}

void ReplayOutputs::writeEstimate(const estimation::EstimatorState& st, bool slide)
{
	tum_.write(bodyPose(st));

	// t, pose, velocity, variances, slips, γ, S, innovations, slide (statesCsvHeader()),
	// written into a buffer with room for the longest possible row.
	if (line_.size() < kStatesCsvColumns * (io::kMaxNumberChars + 1))
		line_.resize(kStatesCsvColumns * (io::kMaxNumberChars + 1));
	char* p = line_.data();
	const auto& v = st.velocity_body;
	const auto fixed = [&p](double x, int prec) { p = io::writeFixed(p, x, prec), *p++ = ','; };
	const auto sci = [&p](double x, int prec) { p = io::writeScientific(p, x, prec), *p++ = ','; };
	fixed(st.t, 6);
	for (double x : {st.position.x(), st.position.y(), st.position.z(), st.euler.x(), st.euler.y(),
	                 st.euler.z()})
		fixed(x, 6);
	for (double x : {v.x(), v.y(), v.z(), st.yaw_rate}) fixed(x, 5);
	for (double x : {st.pose_cov(0, 0), st.pose_cov(1, 1), st.pose_cov(5, 5)}) sci(x, 4);
	for (double x : {st.slip_l, st.slip_r, st.gamma, st.s_hat, st.s_measured, st.innovation.x(),
	                 st.innovation.y(), st.innovation.z()})
		fixed(x, 5);
	*p++ = slide ? '1' : '0', *p++ = ',';
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) sci(st.velocity_gain(i, j), 5);
	fixed(st.accel_horizontal.x(), 5);
	fixed(st.accel_horizontal.y(), 5);
	fixed(st.dt, 6);
	for (double x : {st.pose_cov(0, 1), st.pose_cov(0, 5), st.pose_cov(1, 5)}) sci(x, 4);
	for (int i = 0; i < 3; ++i) sci(st.accel_bias[i], 4);
	for (int i = 0; i < 3; ++i) sci(st.gyro_bias[i], 4);
	const auto& cal = st.calibration;
	for (double x : {cal.s0, cal.s1, cal.wheel_scale}) fixed(x, 5);
	for (double x : {cal.s0_std, cal.s1_std, cal.wheel_scale_std}) sci(x, 3);
	fixed(cal.effective_track_width, 5);
	sci(cal.effective_track_width_std, 3);
	p[-1] = '\n';
	csv_.stream().write(line_.data(), p - line_.data());
	if (archive_)
	{
		state_obs_.assign(st, slide);
		*archive_ << state_obs_;
	}
}

void ReplayOutputs::commit()
{
	handOver();
	if (writer_) writer_->finish();  // throws the writing thread's first error
	tum_.commit();
	csv_.commit();
	if (rawlog_) rawlog_->commit();
}
}  // namespace skidloc::pipeline
