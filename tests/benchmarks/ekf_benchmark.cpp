// Google Benchmark: EKF predict+update steps per second, and `replay` against plain rawlog
// reading of the same file. Run: build/tests/skidloc_benchmarks (see docs/results.md).

#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/io/number_format.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/mapping/register.h>
#include <skidloc/mrpt/register.h>
#include <skidloc/pipeline/replay_outputs.h>
#include <skidloc/pipeline/run.h>

#include <mrpt/obs/CObservationIMU.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <benchmark/benchmark.h>

#include <charconv>
#include <filesystem>
#include <random>

using namespace skidloc;

namespace
{
template <int N>
void BM_EkfCoreStep(benchmark::State& state)
{
	// One IMU step of scheme 3: prediction (13)–(15) and the three scalar body-velocity
	// updates (5), (6), (8) in Joseph form.
	estimation::EkfCore<N> c;
	c.P *= 0.01;
	const estimation::ImuNoise noise;
	std::mt19937 rng(1);
	std::normal_distribution<double> n(0, 0.01);
	Eigen::Vector3d acc(0.1, 0.7, 9.81), gyr(0, 0, -1.05);
	for (auto _ : state)
	{
		acc.x() += n(rng) * 1e-3;
		c.predict(acc, gyr, 0.008, noise);
		benchmark::DoNotOptimize(c.updateBodyVelocity(2, 0.0, 4e-4));
		benchmark::DoNotOptimize(c.updateBodyVelocity(0, 0.67, 2.5e-3));
		benchmark::DoNotOptimize(c.updateBodyVelocity(1, 0.08, 6e-3));
		benchmark::ClobberMemory();
	}
	state.SetItemsProcessed(state.iterations());
}
BENCHMARK_TEMPLATE(BM_EkfCoreStep, 9);
BENCHMARK_TEMPLATE(BM_EkfCoreStep, 15);

void BM_SlipAwareEkfOnImu(benchmark::State& state)
{
	// The whole estimator step (slip estimation, S, gating) through the public interface.
	registerAllClasses_skidloc_mrpt();
	SlipAwareEKF ekf;
	io::RobotConfig r;
	r.wheel_radius = 0.1075, r.track_width = 0.4, r.wheelbase = 0.27, r.mass = 12,
	r.yaw_inertia = 0.5;
	r.encoder_ticks_per_rev = 19150;
	io::YamlSection p(
	    mrpt::containers::yaml::FromText(state.range(0) ? "{estimate_biases: true}" : "{}"),
	    "bench", "params");
	ekf.initialize(r, p);
	double t = 1.7e9;
	for (auto _ : state)
	{
		t += 0.008;
		ekf.onWheelSpeeds({t, 0.008, 8.38, 4.19});
		benchmark::DoNotOptimize(ekf.onImu({t, {0.1, 0.7, 9.81}, {0, 0, -1.05}}));
	}
	state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SlipAwareEkfOnImu)->Arg(0)->Arg(1);

const std::string kRawlog = std::string(SKIDLOC_SOURCE_DIR) + "/rawlogs/figure8.rawlog";

void BM_PlainRawlogRead(benchmark::State& state)
{
	registerAllClasses_skidloc_mrpt();
	std::size_t imu = 0;
	for (auto _ : state)
	{
		io::RawlogReader reader(kRawlog);
		while (auto o = reader.next()) benchmark::DoNotOptimize(o);
		imu += 3876;
	}
	state.SetItemsProcessed(imu);  // IMU samples of the file, for comparison with replay
}
BENCHMARK(BM_PlainRawlogRead)->Unit(benchmark::kMillisecond);

void BM_MrptRawlogRead(benchmark::State& state)
{
	// What any MRPT program does: CFileGZInputStream and CArchive::ReadObject, nothing else.
	registerAllClasses_skidloc_mrpt();
	std::size_t imu = 0;
	for (auto _ : state)
	{
		mrpt::io::CFileGZInputStream f(kRawlog);
		auto a = mrpt::serialization::archiveFrom(f);
		try
		{
			for (;;) benchmark::DoNotOptimize(a.ReadObject());
		}
		catch (const mrpt::serialization::CExceptionEOF&)
		{
		}
		imu += 3876;
	}
	state.SetItemsProcessed(imu);
}
BENCHMARK(BM_MrptRawlogRead)->Unit(benchmark::kMillisecond);

void BM_Replay(benchmark::State& state)
{
	registerAllClasses_skidloc_mrpt();
	mapping::registerClasses();  // the default `pipeline:`'s map stage (idle: no map)
	pipeline::ReplayOptions o;
	o.rawlog = kRawlog;
	o.config =
	    pipeline::PipelineConfig::load(std::string(SKIDLOC_SOURCE_DIR) + "/config/skidloc.yaml");
	o.out_dir = (std::filesystem::temp_directory_path() / "skidloc_bench_replay").string();
	o.write_estimates_rawlog = state.range(0) != 0;
	o.map = false;  // `replay --no-map`: the mapping benchmark measures the map
	std::atomic<bool> stop{false};
	std::size_t imu = 0;
	for (auto _ : state)
	{
		// Into a new folder each time, as a user's run would: replacing the files of the
		// previous run makes ext4 write them back at the rename (auto_da_alloc).
		state.PauseTiming();
		std::filesystem::remove_all(o.out_dir);
		state.ResumeTiming();
		const auto r = pipeline::runReplay(o, stop);
		imu += r.summary["samples"]["imu"].get<std::size_t>();
	}
	state.SetItemsProcessed(imu);
	state.SetLabel(o.write_estimates_rawlog ? "with estimates.rawlog" : "without estimates.rawlog");
}
// Wall time ("Time") and, in "CPU", the CPU time of all threads together: the work that has
// to fit on the machine's cores, steadier than wall time on a noisy one.
BENCHMARK(BM_Replay)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ReplayOutputs(benchmark::State& state)
{
	// The writer's side of a replay of figure8 alone: 3,876 estimates (trajectory.tum,
	// states.csv) and, with Arg(1), estimates.rawlog with its 5,459 input objects copied as
	// stored (what a replay does), with Arg(2) serialised again (what live mode does).
	registerAllClasses_skidloc_mrpt();
	const int mode = static_cast<int>(state.range(0));
	std::vector<mrpt::serialization::CSerializable::Ptr> inputs;
	std::vector<pipeline::RawBytes> raw;
	io::RawlogReader reader(kRawlog);
	{
		pipeline::ReadAhead ahead(reader, 64, 4, true);
		while (auto o = ahead.next())
			inputs.push_back(o), raw.push_back(mode == 1 ? ahead.lastRaw() : pipeline::RawBytes{});
	}
	estimation::EstimatorState st;
	st.pose_cov.setIdentity();
	st.pose_cov *= 1e-4;
	st.velocity_gain.setConstant(0.0123);
	st.accel_horizontal.setConstant(0.4);
	st.slip_l = st.slip_r = 0.05, st.gamma = 0.3, st.s_hat = 0.02, st.dt = 0.008;
	st.innovation.setConstant(0.01);
	const std::string dir = (std::filesystem::temp_directory_path() / "skidloc_bench_out").string();
	for (auto _ : state)
	{
		state.PauseTiming();
		std::filesystem::remove_all(dir);
		std::filesystem::create_directories(dir);
		state.ResumeTiming();
		pipeline::ReplayOutputs out(dir, mode != 0);
		std::size_t k = 0;
		for (std::size_t i = 0; i < inputs.size(); ++i)
		{
			const auto& o = inputs[i];
			out.input(o, raw[i]);
			if (std::dynamic_pointer_cast<mrpt::obs::CObservationIMU>(o))
			{
				st.t = 1.7e9 + 0.008 * k++;
				st.position.x() = 0.001 * k, st.euler.z() = 0.002 * k;
				out.estimate(st, false);
			}
		}
		out.commit();
	}
	state.SetLabel(mode == 0   ? "without estimates.rawlog"
	               : mode == 1 ? "with estimates.rawlog, inputs as stored"
	                           : "with estimates.rawlog, inputs serialised");
}
BENCHMARK(BM_ReplayOutputs)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The number formatting of states.csv and trajectory.tum against std::to_chars.
std::vector<double> formatValues()
{
	std::mt19937 g(1);
	std::lognormal_distribution<double> d(-8, 3);  // variances, gains: many decades
	std::vector<double> v(4096);
	for (auto& x : v) x = d(g);
	return v;
}

void BM_Format(benchmark::State& state)
{
	const auto v = formatValues();
	std::string out;
	char buf[64];
	std::size_t i = 0;
	const int kind = static_cast<int>(state.range(0));
	for (auto _ : state)
	{
		const double x = v[i++ & 4095];
		out.clear();
		switch (kind)
		{
			case 0:
				io::appendFixed(out, x * 1e4, 5);
				break;
			case 1:
				out.append(buf,
				           std::to_chars(buf, buf + 64, x * 1e4, std::chars_format::fixed, 5).ptr);
				break;
			case 2:
				io::appendScientific(out, x, 4);
				break;
			default:
				out.append(buf,
				           std::to_chars(buf, buf + 64, x, std::chars_format::scientific, 4).ptr);
		}
		benchmark::DoNotOptimize(out.data());
	}
	static const char* kNames[] = {"appendFixed", "to_chars fixed", "appendScientific",
	                               "to_chars scientific"};
	state.SetLabel(kNames[kind]);
}
BENCHMARK(BM_Format)->DenseRange(0, 3);
}  // namespace

BENCHMARK_MAIN();
