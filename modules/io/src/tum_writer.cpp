#include <skidloc/io/errors.h>
#include <skidloc/io/input_file.h>
#include <skidloc/io/number_format.h>
#include <skidloc/io/tum_writer.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace skidloc::io
{
TumWriter::TumWriter(const std::string& path) : file_(path, false, AtomicFile::kPerSampleBuffer)
{
	file_.stream() << "# timestamp tx ty tz qx qy qz qw\n";
}

void TumWriter::write(const StampedPose& p)
{
	char line[8 * (kMaxNumberChars + 1)];  // 8 columns at most this long
	char* e = line;
	const auto& q = p.orientation;
	for (double v : {p.t, p.position.x(), p.position.y(), p.position.z()})
		e = writeFixed(e, v, 6), *e++ = ' ';
	for (double v : {q.x(), q.y(), q.z()}) e = writeFixed(e, v, 9), *e++ = ' ';
	e = writeFixed(e, q.w(), 9);
	*e++ = '\n';
	file_.stream().write(line, e - line);
	++count_;
}

std::vector<StampedPose> readTum(const std::string& path)
{
	std::istringstream f(readWholeFile(path, "TUM trajectory", kMaxTextFileBytes));
	std::vector<StampedPose> out;
	std::string line;
	for (int n = 1; std::getline(f, line); ++n)
	{
		if (!line.empty() && line.back() == '\r') line.pop_back();
		if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
		const auto fail = [&](const std::string& what)
		{ throw InputError(path + ": line " + std::to_string(n) + ": " + what); };
		std::istringstream ss(line);
		StampedPose p;
		double qx, qy, qz, qw;
		if (!(ss >> p.t >> p.position.x() >> p.position.y() >> p.position.z() >> qx >> qy >> qz >>
		      qw))
			fail("expected 't x y z qx qy qz qw'");
		if (std::string extra; ss >> extra)
			fail("more than the 8 columns 't x y z qx qy qz qw' (found '" + extra + "')");
		for (double v : {p.t, p.position.x(), p.position.y(), p.position.z(), qx, qy, qz, qw})
			if (!std::isfinite(v)) fail("a value that is not a finite number");
		const double qn = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
		if (std::abs(qn - 1) > 0.1)  // a zero or garbled quaternion; rounding is normalised
			fail("the quaternion (qx qy qz qw) has norm " + std::to_string(qn) + ", not 1");
		if (!out.empty() && !(p.t > out.back().t))
			fail("timestamp " + std::to_string(p.t) + " does not increase (the line before has " +
			     std::to_string(out.back().t) + ")");
		p.orientation = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
		out.push_back(p);
	}
	return out;
}

}  // namespace skidloc::io
