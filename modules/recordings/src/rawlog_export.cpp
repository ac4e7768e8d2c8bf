#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/recordings/rawlog_export.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

namespace skidloc::recordings
{
namespace
{
mrpt::obs::CObservationIMU imuObservation(const ImuRecord& s)
{
	using namespace mrpt::obs;
	CObservationIMU o;
	o.timestamp = mrpt::Clock::fromDouble(s.t);
	o.sensorLabel = "imu";
	o.set(IMU_WX, s.gyro.x()), o.set(IMU_WY, s.gyro.y()), o.set(IMU_WZ, s.gyro.z());
	o.set(IMU_X_ACC, s.accel.x()), o.set(IMU_Y_ACC, s.accel.y()), o.set(IMU_Z_ACC, s.accel.z());
	return o;
}

/** The action over (prev.t, cur.t]. */
CActionSkidSteerMovement wheelAction(const Recording& r, const WheelRecord& prev,
                                     const WheelRecord& cur, const RawlogExport& e)
{
	CActionSkidSteerMovement a;
	a.timestamp = mrpt::Clock::fromDouble(cur.t);
	a.dt = cur.t - prev.t;
	a.geometry = e.geometry;
	switch (r.wheel_quantity)
	{
		case WheelQuantity::speed:
			a.omega_left = cur.left, a.omega_right = cur.right;
			break;
		case WheelQuantity::angle:
			a.omega_left = (cur.left - prev.left) / a.dt;
			a.omega_right = (cur.right - prev.right) / a.dt;
			break;
		case WheelQuantity::ticks:
		{
			const double rad_per_tick = 2 * M_PI / double(r.ticks_per_rev);
			a.omega_left = (cur.left - prev.left) * rad_per_tick / a.dt;
			a.omega_right = (cur.right - prev.right) * rad_per_tick / a.dt;
			a.has_encoder_ticks = true;
			a.encoder_ticks_left = std::llround(cur.left);
			a.encoder_ticks_right = std::llround(cur.right);
			break;
		}
	}
	return a;
}

/** Merges the streams by time into `arch`. */
class Merger
{
public:
	Merger(const Recording& r, const RawlogExport& e, mrpt::serialization::CArchive& arch)
	    : r_(r), e_(e), arch_(arch)
	{
	}

	ExportCounts run()
	{
		std::size_t i = 0, w = 1, c = 0;
		const auto inf = std::numeric_limits<double>::infinity();
		for (;;)
		{
			const double ti = i < r_.imu.size() ? r_.imu[i].t : inf;
			const double tw = w < r_.wheels.size() ? r_.wheels[w].t : inf;
			const double tc = c < r_.clouds.size() ? cloudTime(c) : inf;
			if (ti == inf && tw == inf && tc == inf) break;
			if (tw <= ti && tw <= tc)
			{
				mrpt::obs::CActionCollection acts;
				acts.insert(wheelAction(r_, r_.wheels[w - 1], r_.wheels[w], e_));
				arch_ << acts;
				++w, ++n_.wheel_actions;
			}
			else if (ti <= tc)
				arch_ << imuObservation(r_.imu[i++]), ++n_.imu;
			else
				arch_ << *r_.clouds[c++], ++n_.clouds;
		}
		return n_;
	}

private:
	const Recording& r_;
	const RawlogExport& e_;
	mrpt::serialization::CArchive& arch_;
	ExportCounts n_;

	double cloudTime(std::size_t c) const { return mrpt::Clock::toDouble(r_.clouds[c]->timestamp); }
};
}  // namespace

ExportCounts writeRawlog(const Recording& r, const RawlogExport& e)
{
	io::AtomicPath path(e.rawlog);
	ExportCounts n;
	{
		std::unique_ptr<mrpt::io::CStream> f;
		bool open = false;
		if (e.gzip)
		{
			auto gz = std::make_unique<mrpt::io::CFileGZOutputStream>();
			open = gz->open(path.tempPath());
			f = std::move(gz);
		}
		else
		{
			auto plain = std::make_unique<mrpt::io::CFileOutputStream>();
			open = plain->open(path.tempPath());
			f = std::move(plain);
		}
		if (!open) throw io::InputError("cannot write '" + e.rawlog + "'");
		auto arch = mrpt::serialization::archiveFrom(*f);
		n = Merger(r, e, arch).run();
	}
	std::unique_ptr<io::TumWriter> gt;
	if (!e.reference.empty() && !r.reference.empty())
	{
		gt = std::make_unique<io::TumWriter>(e.reference);
		for (const auto& p : r.reference) gt->write(p);
		n.reference = gt->count();
	}
	path.commit();
	if (gt)
		gt->commit();
	else if (!e.reference.empty())
	{
		// A reference left by an earlier import to the same name belongs to another drive.
		std::error_code ec;
		std::filesystem::remove(e.reference, ec);
	}
	return n;
}

}  // namespace skidloc::recordings
