/// \file dynamics_command.cpp
/// `pmloci dynamics`, `pmloci identify` and `pmloci simulate`: the inverse dynamics along a
/// trajectory with the regressor and the base parameters, identification from noisy simulated
/// torques, and the DCCL closed loop (thesis, chapter 5). SI units in and out (m, rad, s, kg,
/// N m); every output states them.

#include <unistd.h>

#include <chrono>
#include <functional>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/excitation.hpp"
#include "dynamics/identification.hpp"
#include "dynamics/inertial_model_io.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/simulation.hpp"
#include "dynamics/trajectory.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "loci/constraints.hpp"
#include "plotting/time_series_figure.hpp"

namespace pmloci::cli {
namespace {

namespace d = pmloci::dynamics;

struct Loaded {
  geometry::Mechanism m;
  d::InertialModel model;
};

Loaded load(const std::string& path) {
  Loaded l{geometry::load_mechanism(path), {}};
  const auto model = d::load_inertial_model(path, l.m);
  if (!model) {
    throw usage_error(path + ": has no \"dynamics\" block; expected the inertial model "
                             "(data/README.md, e.g. data/mechanisms/prototype_dynamics.json)");
  }
  if (l.m.actuated_count() != 6) {
    throw usage_error(path + ": the dynamics needs 6 actuated joints; the file has " +
                      std::to_string(l.m.actuated_count()));
  }
  l.model = *model;
  return l;
}

void prepare_out(const std::string& out) {
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    throw usage_error("--out: \"" + out + "\" exists and is not a directory");
  }
  std::filesystem::create_directories(out, ec);
  if (ec) throw runtime_failure("--out: cannot create \"" + out + "\": " + ec.message());
}

std::string path_in(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

Json vector_json(const Eigen::VectorXd& v) {
  Json j = Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) j.push_back(v[k]);
  return j;
}

Json units_json() {
  return {{"length", "m"}, {"angle", "rad"}, {"time", "s"}, {"mass", "kg"}, {"torque", "N m"}};
}

/// The states of --trajectory or --fourier (samples over one period, or --duration).
std::vector<d::TrajectorySample> trajectory_states(const std::string& csv, const std::string& fourier,
                                                   int samples) {
  if (csv.empty() == fourier.empty()) {
    throw usage_error("give exactly one of --trajectory FILE.csv and --fourier FILE.json");
  }
  if (!csv.empty()) return d::load_trajectory_csv(csv);
  const d::FourierTrajectory tr = d::load_fourier_trajectory(fourier);
  std::vector<d::TrajectorySample> out;
  for (int k = 0; k < samples; ++k) {
    const double t = tr.period() * k / samples;
    out.push_back({t, tr.state(t)});
  }
  return out;
}

d::BaseParameters base_of(const Loaded& l, bool per_leg) {
  d::ParameterLayout layout;
  layout.legs = static_cast<int>(l.m.legs.size());
  layout.shared_legs = !per_leg;
  return d::base_parameters(l.m, l.model, layout, d::sample_states(l.m, 1, 80));
}

Json base_json(const d::BaseParameters& base, const d::InertialModel& model) {
  const std::vector<std::string> names = base.layout.names();
  Json j;
  j["standard_parameters"] = base.layout.size();
  j["rank"] = base.rank;
  j["rank_decision"] = {{"method", "Gram-Schmidt on unit-norm columns of the stacked regressor at 80 random states (estimate)"},
                        {"smallest_kept_residual", base.kept_singular_value},
                        {"largest_dropped_residual", base.dropped_singular_value}};
  const Eigen::VectorXd truth = base.base_vector(d::parameter_vector(model, base.layout));
  Json list = Json::array();
  for (std::size_t k = 0; k < base.base.size(); ++k) {
    list.push_back({{"name", names[static_cast<std::size_t>(base.base[k])]},
                    {"value_from_file", truth[static_cast<Eigen::Index>(k)]}});
  }
  j["base_parameters"] = list;
  j["regrouping_rules"] = base.rules();
  Json unobs = Json::array();
  for (int k : base.unobservable) unobs.push_back(names[static_cast<std::size_t>(k)]);
  j["no_effect"] = unobs;
  return j;
}

void write_json(const std::string& path, const Json& j) { write_file_atomically(path, j.dump(2) + "\n"); }

// ---- pmloci dynamics --------------------------------------------------------------------------

struct DynamicsOptions {
  std::string mechanism, trajectory, fourier, out;
  int samples = 200;
  bool per_leg = false, no_figures = false;
};

void run_dynamics(const DynamicsOptions& o) {
  if (o.samples < 2) throw usage_error("--samples: expected an integer >= 2, got " + std::to_string(o.samples));
  const Loaded l = load(o.mechanism);
  const std::vector<d::TrajectorySample> traj = trajectory_states(o.trajectory, o.fourier, o.samples);
  const d::BaseParameters base = base_of(l, o.per_leg);
  const std::vector<std::string> labels = actuated_labels(l.m);
  std::string torques = "t[s]";
  for (const auto& s : labels) torques += ",tau_" + s + "[N m]";
  for (const auto& s : labels) torques += "," + s + "[rad]";
  torques += "\n";
  std::string yb = "t[s],row";
  for (int k : base.base) yb += "," + base.layout.names()[static_cast<std::size_t>(k)];
  yb += "\n";
  std::vector<double> time;
  std::vector<std::vector<double>> tau(6);
  double max_tau = 0.0;
  for (const d::TrajectorySample& s : traj) {
    const d::MechanismMotion mo = d::compute_motion(l.m, s.state);
    if (!mo.reachable) {
      throw runtime_failure("the trajectory leaves the workspace at t = " + csv_number(s.t) +
                            " s (leg " + std::to_string(mo.failed_leg + 1) + " cannot reach)");
    }
    const d::InverseDynamics id = d::inverse_dynamics(l.m, l.model, mo);
    const Eigen::MatrixXd y = base.base_columns(d::regressor(l.m, mo, base.layout, l.model));
    std::vector<std::string> row = {csv_number(s.t)};
    for (int a = 0; a < 6; ++a) row.push_back(csv_number(id.tau[a]));
    for (int a = 0; a < 6; ++a) row.push_back(csv_number(mo.theta[a]));
    torques += csv_line(row);
    for (int r = 0; r < 6; ++r) {
      std::vector<std::string> yr = {csv_number(s.t), std::to_string(r + 1)};
      for (Eigen::Index c = 0; c < y.cols(); ++c) yr.push_back(csv_number(y(r, c)));
      yb += csv_line(yr);
    }
    time.push_back(s.t);
    for (int a = 0; a < 6; ++a) tau[static_cast<std::size_t>(a)].push_back(id.tau[a]);
    max_tau = std::max(max_tau, id.tau.cwiseAbs().maxCoeff());
  }
  prepare_out(o.out);
  write_file_atomically(path_in(o.out, "torques.csv"), torques);
  write_file_atomically(path_in(o.out, "base_regressor.csv"), yb);
  Json j;
  j["command"] = "dynamics";
  j["mechanism"] = o.mechanism;
  j["units"] = units_json();
  j["samples"] = traj.size();
  j["max_abs_torque"] = max_tau;
  j["gravity"] = vector_json(l.model.gravity);
  j["actuated_joints"] = labels;
  j["base"] = base_json(base, l.model);
  write_json(path_in(o.out, "dynamics.json"), j);
  if (!o.no_figures) {
    std::vector<std::string> tl;
    for (const auto& s : labels) tl.push_back("tau_" + s);
    plotting::plot_time_series(time, {{"tau [N m]", tl, tau, false}}, o.out, "torques",
                               "Actuator torques along the trajectory (" + l.m.name + ")");
  }
  std::cout << "pmloci dynamics: " << traj.size() << " samples, max |tau| = " << max_tau
            << " N m, " << base.rank << " base parameters of " << base.layout.size()
            << "; wrote " << o.out << "/{torques.csv,base_regressor.csv,dynamics.json"
            << (o.no_figures ? "" : ",torques.svg,torques.png") << "}\n";
}

// ---- pmloci identify --------------------------------------------------------------------------

struct IdentifyOptions {
  std::string mechanism, trajectory, fourier, out;
  int samples = 400;
  int optimise = 0;
  double min_dexterity = 0.02;
  double noise = 0.01;
  unsigned seed = 1;
  bool per_leg = false;
};

/// Feasibility of an exciting trajectory's sample: the mechanical constraints of section 3.3
/// ((3.3), (3.4), (3.7), (3.8)) and, as a stated proxy for the distance from both Type II loci,
/// the dexterity (inverse condition number, geometry::dexterity) of the Jacobians of both
/// actuation cases >= min_dexterity.
std::function<bool(const d::PlatformState&)> excitation_feasibility(const geometry::Mechanism& m,
                                                                    double min_dexterity) {
  geometry::Mechanism case1 = m, case2 = m;
  geometry::set_actuation(case1, {geometry::Joint::theta2, geometry::Joint::theta3});
  geometry::set_actuation(case2, {geometry::Joint::theta1, geometry::Joint::delta_theta3});
  const loci::ConstraintSet set = loci::ConstraintSet::mechanical();
  return [m, case1, case2, set, min_dexterity](const d::PlatformState& st) {
    if (!loci::satisfies_constraints(m, st.pose, set)) return false;
    for (const geometry::Mechanism* c : {&case1, &case2}) {
      Eigen::Matrix<double, 6, 6> j;
      double det = 0.0;
      if (!geometry::jacobian6(*c, st.pose, j, det)) return false;
      if (geometry::dexterity(j, c->characteristic_length) < min_dexterity) return false;
    }
    return true;
  };
}

void run_identify(const IdentifyOptions& o) {
  if (o.samples < 2) throw usage_error("--samples: expected an integer >= 2");
  if (!(o.noise >= 0.0)) throw usage_error("--noise: expected a number >= 0 [N m]");
  if (o.optimise < 0) throw usage_error("--optimise: expected an integer >= 0 (iterations)");
  if (o.optimise > 0 && o.fourier.empty()) throw usage_error("--optimise needs --fourier (the starting trajectory)");
  const Loaded l = load(o.mechanism);
  const d::BaseParameters base = base_of(l, o.per_leg);
  Json excitation;
  std::vector<d::TrajectorySample> traj;
  if (o.optimise > 0) {
    d::ExcitationOptions eo;
    eo.iterations = o.optimise;
    const auto feasible = excitation_feasibility(l.m, o.min_dexterity);
    const d::ExcitationResult ex = d::optimise_excitation(l.m, l.model, base, d::load_fourier_trajectory(o.fourier), feasible, eo);
    excitation = {{"initial_condition", ex.initial_condition}, {"optimised_condition", ex.condition},
                  {"iterations", o.optimise}, {"accepted", ex.accepted},
                  {"feasibility", "constraints (3.3), (3.4), (3.7), (3.8) and dexterity of both actuation cases >= " + csv_number(o.min_dexterity)},
                  {"trajectory", {{"q0", vector_json(ex.trajectory.q0)}, {"base_frequency", ex.trajectory.base_frequency}}}};
    Json a = Json::array(), b = Json::array();
    for (int k = 0; k < 6; ++k) {
      a.push_back(vector_json(ex.trajectory.a.row(k).transpose()));
      b.push_back(vector_json(ex.trajectory.b.row(k).transpose()));
    }
    excitation["trajectory"]["a"] = a;
    excitation["trajectory"]["b"] = b;
    for (int k = 0; k < o.samples; ++k) {
      const double t = ex.trajectory.period() * k / o.samples;
      traj.push_back({t, ex.trajectory.state(t)});
    }
    std::cout << "pmloci identify: exciting trajectory, scaled condition " << ex.initial_condition
              << " -> " << ex.condition << "\n";
  } else {
    traj = trajectory_states(o.trajectory, o.fourier, o.samples);
  }
  std::vector<d::PlatformState> states;
  for (const auto& s : traj) states.push_back(s.state);
  d::Observation obs = d::observe(l.m, l.model, base, states);
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (Eigen::Index k = 0; k < obs.tau.size(); ++k) obs.tau[k] += o.noise * noise(rng);
  const Eigen::VectorXd truth = base.base_vector(d::parameter_vector(l.model, base.layout));
  Json j;
  j["command"] = "identify";
  j["mechanism"] = o.mechanism;
  j["units"] = units_json();
  j["noise_sigma"] = o.noise;
  j["seed"] = o.seed;
  j["samples"] = traj.size();
  j["base"] = base_json(base, l.model);
  if (!excitation.is_null()) j["excitation"] = excitation;
  for (const bool weighted : {false, true}) {
    const d::Estimate est = d::identify(obs, weighted);
    Json e;
    e["rank"] = est.rank;
    e["condition_number_scaled"] = est.condition;
    e["residual_rms"] = est.residual_rms;
    e["noise_sigma_per_actuator"] = vector_json(est.noise_sigma);
    Json list = Json::array();
    const std::vector<std::string> names = base.layout.names();
    for (std::size_t k = 0; k < base.base.size(); ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      list.push_back({{"name", names[static_cast<std::size_t>(base.base[k])]},
                      {"true", truth[kk]},
                      {"estimate", est.value[kk]},
                      {"stddev", est.stddev[kk]},
                      {"error", est.value[kk] - truth[kk]}});
    }
    e["parameters"] = list;
    e["relative_error"] = (est.value - truth).norm() / truth.norm();
    j[weighted ? "weighted_least_squares" : "least_squares"] = e;
    std::cout << "pmloci identify: " << (weighted ? "weighted " : "ordinary ") << "LS, rank "
              << est.rank << ", condition " << est.condition << ", relative error "
              << (est.value - truth).norm() / truth.norm() << "\n";
  }
  prepare_out(o.out);
  write_json(path_in(o.out, "identify.json"), j);
}

// ---- pmloci simulate --------------------------------------------------------------------------

struct SimulateOptions {
  std::string mechanism, fourier, out, mode = "all", initial = "zero";
  d::DcclOptions dccl;
  bool per_leg = false, no_figures = false;
};

void run_simulate(const SimulateOptions& o) {
  if (o.mode != "all" && o.mode != "adaptive" && o.mode != "fixed" && o.mode != "perfect") {
    throw usage_error("--mode: expected adaptive, fixed, perfect or all; got \"" + o.mode + "\"");
  }
  if (o.initial != "zero" && o.initial != "true" && o.initial.rfind("scale:", 0) != 0) {
    throw usage_error("--initial: expected zero, true or scale:F; got \"" + o.initial + "\"");
  }
  double scale = 0.0;
  if (o.initial == "true") scale = 1.0;
  if (o.initial.rfind("scale:", 0) == 0) scale = parse_number(o.initial.substr(6), "--initial", "scale:F with F a number");
  if (!(o.dccl.duration > 0.0) || !(o.dccl.control_period > 0.0)) {
    throw usage_error("--duration and --period: expected numbers > 0 [s]");
  }
  const Loaded l = load(o.mechanism);
  const d::FourierTrajectory tr = d::load_fourier_trajectory(o.fourier);
  const d::BaseParameters base = base_of(l, o.per_leg);
  const Eigen::VectorXd truth = base.base_vector(d::parameter_vector(l.model, base.layout));
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(truth.size());
  for (int k = 0; k < 200; ++k) {
    const d::MechanismMotion md = d::compute_motion(l.m, tr.state(tr.period() * k / 200));
    if (!md.reachable) throw runtime_failure("the desired trajectory leaves the workspace");
    gamma += base.base_columns(d::regressor(l.m, md, base.layout, l.model)).colwise().squaredNorm().transpose() / 200.0;
  }
  gamma = gamma.cwiseMax(1e-12).cwiseInverse();
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  Json j;
  j["command"] = "simulate";
  j["mechanism"] = o.mechanism;
  j["units"] = units_json();
  j["controller"] = {{"law", "DCCL (Sadegh-Horowitz), eqs. (5.42)-(5.49)"},
                     {"sigma_p", o.dccl.sigma_p}, {"sigma_v", o.dccl.sigma_v},
                     {"sigma_n", o.dccl.sigma_n}, {"lambda_p", o.dccl.lambda_p},
                     {"adaptation", o.dccl.adaptation}, {"control_period", o.dccl.control_period},
                     {"integrator", "RK4 at the control period, zero-order hold"},
                     {"gamma", "adaptation / mean squared column of the desired base regressor"}};
  std::vector<double> time;
  std::vector<plotting::TimeSeriesPanel> panels;
  plotting::TimeSeriesPanel err{"|e| [rad]", {}, {}, true};
  std::string csv;
  for (const std::string mode : {"fixed", "adaptive", "perfect"}) {
    if (o.mode != "all" && o.mode != mode) continue;
    d::DcclOptions opt = o.dccl;
    opt.adapt = mode == "adaptive";
    const Eigen::VectorXd init = mode == "perfect" ? truth : Eigen::VectorXd(scale * truth);
    const auto start = std::chrono::steady_clock::now();
    const d::DcclResult r = d::simulate_dccl(l.m, l.model, base, tr, init, gamma, opt, [&](double f) {
      if (tty) std::cerr << "\rpmloci simulate: " << mode << " " << static_cast<int>(100 * f) << " %" << std::flush;
    });
    if (tty) std::cerr << "\n";
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.completed) throw runtime_failure("the " + mode + " simulation left the workspace");
    j[mode] = {{"rms_error_first_period", r.rms_error_first_period},
               {"rms_error_last_period", r.rms_error_last_period},
               {"max_abs_error", r.max_abs_error}, {"max_abs_estimate", r.max_abs_estimate},
               {"final_estimate", vector_json(r.samples.back().estimate)}, {"wall_time_s", wall}};
    std::cout << "pmloci simulate: " << mode << ": RMS |e| first period " << r.rms_error_first_period
              << " rad, last period " << r.rms_error_last_period << " rad\n";
    if (time.empty()) {
      for (const auto& s : r.samples) time.push_back(s.t);
    }
    std::vector<double> e;
    for (const auto& s : r.samples) e.push_back(std::max(s.error.norm(), 1e-12));
    err.labels.push_back(mode);
    err.values.push_back(e);
    if (mode == "adaptive") {
      plotting::TimeSeriesPanel est{"estimate / |true| [-]", {}, {}, false};
      for (Eigen::Index k = 0; k < std::min<Eigen::Index>(6, truth.size()); ++k) {
        est.labels.push_back(base.layout.names()[static_cast<std::size_t>(base.base[static_cast<std::size_t>(k)])]);
        std::vector<double> v;
        for (const auto& s : r.samples) v.push_back(s.estimate[k] / std::max(std::abs(truth[k]), 1e-12));
        est.values.push_back(v);
      }
      panels.push_back(est);
    }
    csv += "# " + mode + "\nt[s],|e|[rad]\n";
    for (const auto& s : r.samples) csv += csv_line({csv_number(s.t), csv_number(s.error.norm())});
  }
  panels.insert(panels.begin(), err);
  prepare_out(o.out);
  write_json(path_in(o.out, "simulate.json"), j);
  write_file_atomically(path_in(o.out, "tracking.csv"), csv);
  if (!o.no_figures) plotting::plot_time_series(time, panels, o.out, "tracking", "DCCL tracking error and estimates");
}

void add_trajectory_options(CLI::App& sub, std::string& csv, std::string& fourier) {
  sub.add_option("--trajectory", csv, std::string("platform trajectory CSV, header ") + d::kTrajectoryCsvHeader + " (SI)");
  sub.add_option("--fourier", fourier, "Fourier trajectory JSON {q0, base_frequency, a, b} (SI; data/README.md)");
}

}  // namespace

void add_dynamics_commands(CLI::App& app) {
  {
    auto o = std::make_shared<DynamicsOptions>();
    CLI::App* sub = app.add_subcommand("dynamics", "Inverse dynamics along a trajectory: torques, base regressor, base parameters (thesis 5.2)");
    sub->add_option("mechanism", o->mechanism, "mechanism file with a dynamics block")->required();
    add_trajectory_options(*sub, o->trajectory, o->fourier);
    sub->add_option("--samples", o->samples, "samples over one period of --fourier (default 200)");
    sub->add_flag("--per-leg", o->per_leg, "one parameter set per leg (default: shared legs, (5.35))");
    sub->add_option("--out", o->out, "output directory")->required();
    sub->add_flag("--no-figures", o->no_figures, "do not draw torques.svg/png");
    sub->callback([o] { run_dynamics(*o); });
  }
  {
    auto o = std::make_shared<IdentifyOptions>();
    CLI::App* sub = app.add_subcommand("identify", "Least-squares identification of the base parameters from noisy simulated torques (thesis 5.3.2)");
    sub->add_option("mechanism", o->mechanism, "mechanism file with a dynamics block")->required();
    add_trajectory_options(*sub, o->trajectory, o->fourier);
    sub->add_option("--samples", o->samples, "samples over one period of --fourier (default 400)");
    sub->add_option("--noise", o->noise, "standard deviation of the torque noise [N m] (default 0.01)");
    sub->add_option("--seed", o->seed, "noise seed (default 1)");
    sub->add_flag("--per-leg", o->per_leg, "one parameter set per leg");
    sub->add_option("--optimise", o->optimise, "optimise the --fourier trajectory's condition number for this many iterations (default 0: off)");
    sub->add_option("--min-dexterity", o->min_dexterity, "feasibility of the optimised trajectory: dexterity of both actuation cases >= this (default 0.02)");
    sub->add_option("--out", o->out, "output directory")->required();
    sub->callback([o] { run_identify(*o); });
  }
  {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* sub = app.add_subcommand("simulate", "DCCL adaptive control in closed loop (thesis 5.3.1, Fig. 5.2)");
    sub->add_option("mechanism", o->mechanism, "mechanism file with a dynamics block (the plant)")->required();
    sub->add_option("--fourier", o->fourier, "desired Fourier trajectory JSON (SI)")->required();
    sub->add_option("--duration", o->dccl.duration, "simulated time [s] (default 10)");
    sub->add_option("--period", o->dccl.control_period, "control period [s] (default 0.001)");
    sub->add_option("--sigma-p", o->dccl.sigma_p, "K_p [N m/rad] (default 200)");
    sub->add_option("--sigma-v", o->dccl.sigma_v, "K_v [N m s/rad] (default 20)");
    sub->add_option("--sigma-n", o->dccl.sigma_n, "sigma_n of (5.48) [N m s/rad^3] (default 100)");
    sub->add_option("--lambda", o->dccl.lambda_p, "lambda_p [1/s] (default 20)");
    sub->add_option("--adaptation", o->dccl.adaptation, "adaptation gain scale (default 1)");
    sub->add_option("--initial", o->initial, "initial estimates: zero, true or scale:F (F x true) (default zero)");
    sub->add_option("--mode", o->mode, "adaptive, fixed, perfect or all (default all)");
    sub->add_flag("--per-leg", o->per_leg, "one parameter set per leg");
    sub->add_option("--out", o->out, "output directory")->required();
    sub->add_flag("--no-figures", o->no_figures, "do not draw tracking.svg/png");
    sub->callback([o] { run_simulate(*o); });
  }
}

}  // namespace pmloci::cli
