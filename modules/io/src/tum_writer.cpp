#include <skidloc/io/errors.h>
#include <skidloc/io/number_format.h>
#include <skidloc/io/tum_writer.h>

#include <cmath>
#include <cstdio>
#include <fstream>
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
	std::ifstream f(path);
	if (!f) throw InputError(path + ": cannot open TUM trajectory");
	std::vector<StampedPose> out;
	std::string line;
	for (int n = 1; std::getline(f, line); ++n)
	{
		if (line.empty() || line[0] == '#') continue;
		std::istringstream ss(line);
		StampedPose p;
		double qx, qy, qz, qw;
		if (!(ss >> p.t >> p.position.x() >> p.position.y() >> p.position.z() >> qx >> qy >> qz >>
		      qw))
			throw InputError(path + ": line " + std::to_string(n) +
			                 ": expected 't x y z qx qy qz qw'");
		p.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
		out.push_back(p);
	}
	return out;
}

}  // namespace skidloc::io
