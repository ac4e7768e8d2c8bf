#include <skidloc/eval/state_metrics.h>
#include <skidloc/io/csv_table.h>

#include <algorithm>
#include <cmath>

namespace skidloc::eval
{
StateMetrics compareStates(const io::CsvTable& est, const io::CsvTable& tru)
{
	const auto te = est.numbers("t"), tt = tru.numbers("t");
	const auto sl = est.numbers("slip_l"), sr = est.numbers("slip_r"),
	           se = est.numbers("s_measured");
	const auto tl = tru.numbers("slip_l"), trr = tru.numbers("slip_r"), ts = tru.numbers("S");
	const auto wl = tru.numbers("omega_l"), wr = tru.numbers("omega_r");
	std::vector<double> el, er, es;
	for (std::size_t i = 0; i < te.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), te[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - te[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		const bool rolling = std::abs(wl[k]) > 0.5 && std::abs(wr[k]) > 0.5;  // [rad/s]
		if (rolling && std::isfinite(sl[i])) el.push_back(std::abs(sl[i] - tl[k]));
		if (rolling && std::isfinite(sr[i])) er.push_back(std::abs(sr[i] - trr[k]));
		if (std::isfinite(se[i]) && std::isfinite(ts[k])) es.push_back(std::abs(se[i] - ts[k]));
	}
	return {ErrorStats::of(el), ErrorStats::of(er), ErrorStats::of(es)};
}
}  // namespace skidloc::eval
