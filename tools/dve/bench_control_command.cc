// dve bench mpc / dve bench flight: speed of the MPC solve and of a truth-fed flight without
// rendering, each beside a baseline measured in the same process.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <vector>

#include "sim/control/linear_mpc.h"
#include "sim/control/position_controller.h"
#include "sim/loop/closed_loop.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"

namespace dve::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, q * v.size()))];
}

// MPC problems along the scenario's flight reference, one per control tick, from states a few
// centimetres off the reference (`offset_m` = 0.03, as in flight) or far off it (bounds bind).
std::vector<MpcProblem> ProblemsAlongReference(const Scenario& scenario, double offset_m) {
  const MpcConfig& config = scenario.control.mpc;
  const FlightReference reference =
      MakeFlightReference(scenario.reference, scenario.world.start_p_WB);
  const PositionController steady(config, ToSeconds(scenario.rates.control_period_ns()));
  std::vector<MpcProblem> problems;
  const double dt = ToSeconds(scenario.rates.control_period_ns());
  for (double t = 0.0; t < scenario.duration_s; t += dt) {
    MpcProblem p;
    MpcInput u0;
    MpcState x_now;
    steady.SteadyState(reference.At(t), Eigen::Vector3d::Zero(), x_now, u0);
    const double phase = 0.37 * t;
    p.x0 = x_now;
    p.x0.head<3>() += offset_m * Eigen::Vector3d(std::sin(phase), std::cos(1.3 * phase), 0.5);
    p.u_previous = u0;
    for (int k = 0; k < config.horizon_steps; ++k) {
      MpcState x_ss;
      MpcInput u_ss;
      steady.SteadyState(reference.At(t + k * config.prediction_step_s), Eigen::Vector3d::Zero(),
                         x_ss, u_ss);
      p.u_ref.push_back(u_ss);
      steady.SteadyState(reference.At(t + (k + 1) * config.prediction_step_s),
                         Eigen::Vector3d::Zero(), x_ss, u_ss);
      p.x_ref.push_back(x_ss);
    }
    problems.push_back(p);
  }
  return problems;
}

struct SolveStats {
  double median_ms, p95_ms;
  long alglib, closed_form, fallback, on_bound;
};

SolveStats TimeSolves(const MpcConfig& config, const std::vector<MpcProblem>& problems) {
  LinearMpc mpc(config);
  std::vector<double> ms;
  SolveStats s{0, 0, 0, 0, 0, 0};
  const Eigen::VectorXd lower = mpc.u_min().replicate(mpc.horizon(), 1);
  const Eigen::VectorXd upper = mpc.u_max().replicate(mpc.horizon(), 1);
  for (const MpcProblem& p : problems) {
    const auto a = Clock::now();
    const MpcSolution solution = mpc.Solve(p);
    ms.push_back(Milliseconds(a, Clock::now()));
    s.fallback += solution.used_fallback;
    s.closed_form += solution.closed_form;
    s.alglib += !solution.used_fallback && !solution.closed_form;
    s.on_bound += ((solution.plan - lower).minCoeff() < 1e-9 ||
                   (upper - solution.plan).minCoeff() < 1e-9);
  }
  s.median_ms = Percentile(ms, 0.5);
  s.p95_ms = Percentile(ms, 0.95);
  return s;
}

// The baseline: ALGLIB alone on the same QPs (gradient prepared beforehand).
double TimeBareQp(const MpcConfig& config, const std::vector<MpcProblem>& problems) {
  LinearMpc mpc(config);
  const Eigen::VectorXd lower = mpc.u_min().replicate(mpc.horizon(), 1);
  const Eigen::VectorXd upper = mpc.u_max().replicate(mpc.horizon(), 1);
  const BoxQp qp(mpc.hessian(), lower, upper, 0.5 * (upper - lower));
  std::vector<Eigen::VectorXd> gradients;
  for (const MpcProblem& p : problems) gradients.push_back(mpc.Gradient(p));
  std::vector<double> ms;
  Eigen::VectorXd start = Eigen::VectorXd::Zero(lower.size());
  for (const Eigen::VectorXd& g : gradients) {
    const auto a = Clock::now();
    start = qp.Solve(g, start).x;
    ms.push_back(Milliseconds(a, Clock::now()));
  }
  return Percentile(ms, 0.5);
}

int RunBenchMpc(const std::string& scenario_path) {
  const Scenario scenario = LoadScenarioFile(scenario_path);
  MpcConfig alglib = scenario.control.mpc;
  alglib.unconstrained_first = false;
  MpcConfig fast = scenario.control.mpc;
  fast.unconstrained_first = true;
  const auto flight = ProblemsAlongReference(scenario, 0.03);
  const auto hard = ProblemsAlongReference(scenario, 2.0);
  std::printf("MPC solve (%d steps x %g s, %d variables), problems along %s (%zu each):\n",
              alglib.horizon_steps, alglib.prediction_step_s, 3 * alglib.horizon_steps,
              scenario.name.c_str(), flight.size());
  const double bare = TimeBareQp(alglib, flight);
  const SolveStats a = TimeSolves(alglib, flight);
  const SolveStats f = TimeSolves(fast, flight);
  const SolveStats h = TimeSolves(alglib, hard);
  std::printf("  baseline: bare ALGLIB QuickQP on the same QPs   median %.4f ms\n", bare);
  std::printf("  MPC, ALGLIB every tick, 3 cm off reference     median %.4f ms  p95 %.4f ms  "
              "(%.2fx baseline; %ld QP, %ld fallback; a bound binds in %ld)\n",
              a.median_ms, a.p95_ms, a.median_ms / bare, a.alglib, a.fallback, a.on_bound);
  std::printf("  MPC, ALGLIB every tick, 2 m off reference      median %.4f ms  p95 %.4f ms  "
              "(%ld QP, %ld fallback; a bound binds in %ld)\n",
              h.median_ms, h.p95_ms, h.alglib, h.fallback, h.on_bound);
  std::printf("  MPC, closed form first (default), 3 cm off     median %.4f ms  p95 %.4f ms  "
              "(%ld closed form, %ld QP)\n",
              f.median_ms, f.p95_ms, f.closed_form, f.alglib);
  const bool met = a.median_ms <= 0.5 && h.median_ms <= 0.5;
  std::printf("target: median <= 0.5 ms with ALGLIB every tick: %s\n", met ? "met" : "NOT met");
  return met ? kExitSuccess : kExitCriteriaFailed;
}

int RunBenchFlight(const std::string& scenario_path, int repeats) {
  const Scenario scenario = LoadScenarioFile(scenario_path);
  std::vector<double> wall_s, cpu_s;
  LoopSummary summary;
  for (int r = 0; r < repeats; ++r) {
    const auto a = Clock::now();
    const std::clock_t c = std::clock();
    auto loop = ClosedLoop::ForScenario(scenario, nullptr);
    loop->Run();
    cpu_s.push_back(static_cast<double>(std::clock() - c) / CLOCKS_PER_SEC);
    wall_s.push_back(Milliseconds(a, Clock::now()) / 1e3);
    summary = loop->summary();
  }
  // Baseline: the bare plant stepped as many ticks with rotors at hover.
  Plant plant = Plant::Load(WorldModelFiles(scenario.world),
                            scenario.rates.physics_period_ns());
  plant.Reset(scenario.world.start_p_WB + Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
  const std::clock_t c = std::clock();
  for (std::int64_t i = 0; i < summary.ticks; ++i) plant.Step();
  const double bare_cpu = static_cast<double>(std::clock() - c) / CLOCKS_PER_SEC;

  const double wall = Percentile(wall_s, 0.5), cpu = Percentile(cpu_s, 0.5);
  std::printf("truth-fed flight %s, %.1f s simulated, %lld ticks, no rendering, no recording "
              "(median of %d):\n",
              scenario.name.c_str(), summary.simulated_s, static_cast<long long>(summary.ticks),
              repeats);
  std::printf("  wall %.3f s = %.0fx real time; CPU %.3f s = %.0fx real time\n", wall,
              summary.simulated_s / wall, cpu, summary.simulated_s / cpu);
  std::printf("  baseline: bare plant stepping, CPU %.3f s (%.0fx real time); the loop costs "
              "%.2fx that\n",
              bare_cpu, summary.simulated_s / bare_cpu, cpu / bare_cpu);
  std::printf("  MPC: %ld closed form, %ld ALGLIB QP, %ld fallbacks\n",
              summary.controller.closed_form_solves, summary.controller.qp_solves,
              summary.controller.lqr_fallbacks);
  const bool met = summary.simulated_s / cpu >= 200.0;
  std::printf("target: >= 200x real time (CPU time, robust to other load on the machine): %s\n",
              met ? "met" : "NOT met");
  return met ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddBenchMpcCommand(CLI::App& app, int& exit_code) {
  CLI::App* bench = BenchGroup(app).add_subcommand(
      "mpc", "MPC solve time along a flight, ALGLIB every tick and closed form first");
  auto scenario = std::make_shared<std::string>("scenarios/rectangle_flight_truth.yaml");
  bench->add_option("scenario", *scenario, "Scenario whose controller and reference are used")
      ->default_str(*scenario);
  bench->callback([scenario, &exit_code] {
    try {
      exit_code = RunBenchMpc(*scenario);
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

void AddBenchFlightCommand(CLI::App& app, int& exit_code) {
  CLI::App* bench = BenchGroup(app).add_subcommand(
      "flight", "Real-time factor of a truth-fed flight without rendering vs bare physics");
  auto scenario = std::make_shared<std::string>("scenarios/rectangle_flight_truth.yaml");
  auto repeats = std::make_shared<int>(3);
  bench->add_option("scenario", *scenario, "Flight scenario")->default_str(*scenario);
  bench->add_option("--repeats", *repeats, "Runs to take the median of")
      ->check(CLI::Range(1, 100));
  bench->callback([scenario, repeats, &exit_code] {
    try {
      exit_code = RunBenchFlight(*scenario, *repeats);
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kExitBadInput;
    } catch (const MujocoError& e) {
      std::cerr << "dve bench flight: " << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace dve::cli
