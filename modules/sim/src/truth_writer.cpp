#include <skidloc/kinematics/icr.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/sim/simulator.h>
#include <skidloc/sim/truth_writer.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace skidloc::sim
{
namespace
{
const char* kWheelNames[dynamics::kWheels] = {"front_left", "rear_left", "front_right",
                                              "rear_right"};

std::string fmt(const char* f, double v)
{
	char b[64];
	std::snprintf(b, sizeof(b), f, v);
	return b;
}
}  // namespace

TruthWriter::TruthWriter(const SimOutputs& out, const Scenario& sc, const io::RobotConfig& robot,
                         unsigned long seed)
    : sc_(sc),
      robot_(robot),
      seed_(seed),
      gt_(out.gt_tum),
      csv_(out.truth_csv),
      slides_file_(out.slides_json)
{
	gt_.stream() << "# ground truth of " << sc.name << " (seed " << seed
	             << "): pose of G, positions quantised to " << sc.sensors.ground_truth.resolution
	             << " m\n# timestamp tx ty tz qx qy qz qw\n";
	csv_.stream() << "t,x,y,yaw,v_x,v_y,yaw_rate,omega_l,omega_r,slip_l,slip_r,"
	                 "lateral_slip_fl,lateral_slip_rl,lateral_slip_fr,lateral_slip_rr,S,gamma,"
	                 "terrain_fl,terrain_rl,terrain_fr,terrain_rr,sliding\n";
}

void TruthWriter::step(
    double t, const dynamics::PlanarState&, const dynamics::DynamicsOutput& d, double, double,
    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground, double dt)
{
	bool any = false;
	for (int i = 0; i < dynamics::kWheels; ++i)
	{
		materials_[i] = ground[i]->name;
		any = any || d.wheels[i].sliding;
	}
	const double te = kSimEpoch + t;
	last_t_ = te;
	if (any)
	{
		sliding_time_ += dt;
		if (!open_) open_ = SlideInterval{te, te, {}, {}};
		open_->end = te;
		for (int i = 0; i < dynamics::kWheels; ++i)
			if (d.wheels[i].sliding)
			{
				open_->wheels[i] = true;
				if (std::find(open_->materials.begin(), open_->materials.end(), materials_[i]) ==
				    open_->materials.end())
					open_->materials.push_back(materials_[i]);
			}
	}
	else if (open_ && te - open_->end > sc_.slide_merge_gap)
	{
		slides_.push_back(*open_);
		open_.reset();
	}
}

void TruthWriter::imuSample(double t, const dynamics::PlanarState& s,
                            const dynamics::DynamicsOutput& d, double wl, double wr)
{
	const double lam_l = d.wheels[0].slip, lam_r = d.wheels[2].slip;  // equal on each side
	const auto S = kinematics::longitudinalIcr({s.v_x, s.v_y, s.yaw_rate}, 0.05);
	const double gamma = kinematics::gammaFromWheels(wl, wr, lam_l, lam_r);
	bool sliding = false;
	for (const auto& w : d.wheels) sliding = sliding || w.sliding;
	auto& o = csv_.stream();
	o << fmt("%.4f", kSimEpoch + t) << ',' << fmt("%.6f", s.x) << ',' << fmt("%.6f", s.y) << ','
	  << fmt("%.6f", s.yaw) << ',' << fmt("%.6f", s.v_x) << ',' << fmt("%.6f", s.v_y) << ','
	  << fmt("%.6f", s.yaw_rate) << ',' << fmt("%.5f", wl) << ',' << fmt("%.5f", wr) << ','
	  << fmt("%.6f", lam_l) << ',' << fmt("%.6f", lam_r);
	for (const auto& w : d.wheels) o << ',' << fmt("%.6f", w.lateral_slip);
	o << ',' << (S ? fmt("%.6f", *S) : std::string("nan")) << ',' << fmt("%.6f", gamma);
	for (const auto& m : materials_) o << ',' << m;
	o << ',' << (sliding ? 1 : 0) << '\n';
}

void TruthWriter::groundTruth(double t, const dynamics::PlanarState& s)
{
	const double res = sc_.sensors.ground_truth.resolution;
	const auto q = [res](double v) { return res > 0 ? std::round(v / res) * res : v; };
	const Eigen::Quaterniond r(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
	char line[200];
	std::snprintf(line, sizeof(line), "%.4f %.6f %.6f 0.000000 0.000000000 0.000000000 %.9f %.9f\n",
	              kSimEpoch + t, q(s.x), q(s.y), r.z(), r.w());
	gt_.stream() << line;
}

void TruthWriter::finish(SimStats& st)
{
	if (open_) slides_.push_back(*open_), open_.reset();
	nlohmann::ordered_json j;
	j["scenario"] = sc_.name;
	j["seed"] = seed_;
	j["criterion"] =
	    sc_.model == Scenario::Model::kinematic_icr
	        ? "kinematic ICR model: any wheel on a material with lateral drift, while moving"
	        : "any wheel with |slip| > lambda_m (longitudinal, eq. 25) or |lateral slip| > its "
	          "lateral peak, of the material under it";
	j["merge_gap"] = sc_.slide_merge_gap;
	j["intervals"] = nlohmann::ordered_json::array();
	for (const auto& s : slides_)
	{
		nlohmann::ordered_json i;
		i["start"] = s.start;
		i["end"] = s.end;
		i["duration"] = s.end - s.start;
		std::vector<std::string> w;
		for (int k = 0; k < dynamics::kWheels; ++k)
			if (s.wheels[k]) w.push_back(kWheelNames[k]);
		i["wheels"] = w;
		i["materials"] = s.materials;
		j["intervals"].push_back(i);
	}
	j["sliding_time"] = sliding_time_;
	slides_file_.stream() << j.dump(2) << "\n";
	st.slides = slides_.size();
	st.sliding_time = sliding_time_;
	gt_.commit();
	csv_.commit();
	slides_file_.commit();
}

}  // namespace skidloc::sim
