#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace skidloc::io
{
TumWriter::TumWriter(const std::string& path) : file_(path)
{
	file_.stream() << "# timestamp tx ty tz qx qy qz qw\n";
}

void TumWriter::write(const StampedPose& p)
{
	char line[256];
	const auto& q = p.orientation;
	std::snprintf(
		line, sizeof(line), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.t, p.position.x(),
		p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w());
	file_.stream() << line;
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
		if (!(ss >> p.t >> p.position.x() >> p.position.y() >> p.position.z() >> qx >> qy >>
			  qz >> qw))
			throw InputError(path + ": line " + std::to_string(n) + ": expected 't x y z qx qy qz qw'");
		p.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
		out.push_back(p);
	}
	return out;
}

}  // namespace skidloc::io
