#include "mot/io/sim_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "mot/dynamics/inverse_dynamics.h"
#include "mot/sim/simulator.h"
#include "measurements.h"
#include "problem_columns.h"
#include "run_recorder.h"

namespace mot::io {

using detail::elapsedUs;

namespace {

// sim::Options for p: the run's dt, and motors driven by torque for inverse dynamics.
sim::Options simOptions(const LoadedProblem& p) {
  const SimSettings& settings = p.sim();
  sim::Options options = settings.options;
  options.dt = p.run().dt;
  // Inverse dynamics drives motors: the solution's τ each cycle, from the measured state.
  if (p.isInverseDynamics()) {
    if (settings.model_state == SimSettings::ModelState::Reference)
      throw std::invalid_argument(p.path() + ": sim.model_state: reference is for velocity problems (an inverse-"
                                             "dynamics controller works from the measured state)");
    options.actuation = sim::Actuation::Torque;
  }
  return options;
}

// The simulator of p's robot and world; a contact link the scene cannot place is reported at its line of
// the problem file.
void buildSimulator(LoadedProblem& p, const sim::Options& options, std::optional<sim::Simulator>& built) {
  try {
    built.emplace(p.modelPath(), p.loadOptions(), options, p.model());
  } catch (const sim::ContactLinkError& e) {
    const SimSettings& settings = p.sim();
    if (e.index() >= settings.contact_locations.size()) throw;
    const SimSettings::Location& at = settings.contact_locations[e.index()];
    std::string reason = e.what();
    if (reason.rfind("sim: ", 0) == 0) reason = reason.substr(5);
    throw FileError(p.path(), at.line, at.column, at.key, reason);
  }
}

// The log's columns after the problem's own (problem_columns.h): the servo reference, the joint torques,
// each contact's wrench, state and slip, the force-torque sensors, the physics step's time.
struct SimColumns {
  int ref = 0, tau = 0, contact = 0, ft = 0, sim = 0;
  SimColumns(const model::ModelInterface& model, const std::vector<std::string>& contact_links,
             const std::vector<std::string>& ft_sensors, std::vector<std::string>& columns) {
    const int first_v = model.isFloatingBase() ? 6 : 0, first_q = model.isFloatingBase() ? 7 : 0;
    const auto qnames = coordinateNames(model, false), vnames = coordinateNames(model, true);
    ref = static_cast<int>(columns.size());
    for (int i = first_q; i < model.nq(); ++i) columns.push_back("qref_" + qnames[static_cast<std::size_t>(i)].substr(2));
    tau = static_cast<int>(columns.size());
    for (int i = first_v; i < model.nv(); ++i) columns.push_back("tau_" + vnames[static_cast<std::size_t>(i)].substr(2));
    contact = static_cast<int>(columns.size());
    for (const auto& link : contact_links)
      for (const char* a : {"_fx", "_fy", "_fz", "_tx", "_ty", "_tz", "_contact", "_slip_mm"}) columns.push_back(link + a);
    ft = static_cast<int>(columns.size());
    for (const auto& link : ft_sensors)
      for (const char* a : {"_fx", "_fy", "_fz", "_tx", "_ty", "_tz"}) columns.push_back("ft_" + link + a);
    sim = static_cast<int>(columns.size());
    columns.push_back("sim_us");
  }
};

// Each contact's slip (mm, in the ground plane) since it last touched down, and the cycles a contact that
// touched at the start spends off the ground; its wrench, state and slip into the log row.
class ContactWatch {
 public:
  explicit ContactWatch(const sim::Simulator& simulator)
      : start_(static_cast<std::size_t>(simulator.contacts())),
        touching_(start_.size(), 0),
        touched_at_start_(start_.size(), 0) {
    for (std::size_t i = 0; i < start_.size(); ++i)
      start_[i] = simulator.contactPose(static_cast<int>(i)).translation().head<2>();
  }

  void observe(int cycle, const sim::Simulator& simulator, int column, Eigen::VectorXd& row, SimResult& result) {
    for (std::size_t si = 0; si < start_.size(); ++si) {
      const int i = static_cast<int>(si), c = column + 8 * i;
      row.segment<6>(c) = simulator.contactWrench(i);
      const bool now = simulator.inContact(i);
      if (cycle == 0) touched_at_start_[si] = now;
      if (now && !touching_[si]) start_[si] = simulator.contactPose(i).translation().head<2>();
      touching_[si] = now;
      double slip = 0.0;
      if (now) {
        slip = 1e3 * (simulator.contactPose(i).translation().head<2>() - start_[si]).norm();
        result.max_slip_mm[i] = std::max(result.max_slip_mm[i], slip);
      } else if (touched_at_start_[si]) {
        ++result.lift_off_cycles[i];
      }
      row[c + 6] = now ? 1.0 : 0.0;
      row[c + 7] = slip;
    }
  }

 private:
  std::vector<Eigen::Vector2d> start_;
  std::vector<char> touching_, touched_at_start_;
};

// A fall: the floating base below a fraction of its initial height above the ground, or tilted past a
// limit from its initial z axis (sim.fall_height_ratio, sim.fall_tilt).
class FallWatch {
 public:
  FallWatch(const sim::Simulator& simulator, bool floating_base) : floating_(floating_base) {
    if (!floating_) return;
    height0_ = simulator.q()[2] - simulator.groundHeight();
    z0_ = baseZ(simulator.q());
  }
  /// Why the robot has fallen, or "" if it has not.
  std::string check(const sim::Simulator& simulator, const SimSettings& settings) const {
    if (!floating_) return "";
    const double height = simulator.q()[2] - simulator.groundHeight();
    const double tilt = std::acos(std::clamp(baseZ(simulator.q()).dot(z0_), -1.0, 1.0));
    char why[160] = "";
    if (height < settings.fall_height_ratio * height0_)
      std::snprintf(why, sizeof why, "base %.3f m above the ground (started at %.3f m)", height, height0_);
    else if (tilt > settings.fall_tilt)
      std::snprintf(why, sizeof why, "base tilted %.2f rad", tilt);
    return why;
  }

 private:
  static Eigen::Vector3d baseZ(const Eigen::VectorXd& q) {
    return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix().col(2);
  }
  bool floating_;
  double height0_ = 0.0;
  Eigen::Vector3d z0_ = Eigen::Vector3d::UnitZ();
};

}  // namespace

SimResult runSimulation(LoadedProblem& p, const std::function<void(int, int)>& progress) {
  RunOptions options;
  options.progress = progress;
  return runSimulation(p, options);
}

SimResult runSimulation(LoadedProblem& p, const RunOptions& run_options) {
  if (p.isForceProblem()) throw std::invalid_argument(p.path() + ": mot sim needs a velocity or inverse-dynamics problem (this one's x is the contact wrenches)");
  auto& model = p.model();
  const int nq = model.nq(), nv = model.nv();
  const int first_v = model.isFloatingBase() ? 6 : 0, first_q = model.isFloatingBase() ? 7 : 0;
  const SimSettings& settings = p.sim();
  const bool id = p.isInverseDynamics();
  sim::Options options = simOptions(p);
  detail::Measurements measurements(p);
  options.ft_sensors = measurements.sensorLinks();  // the admittance tasks' sensors, in its order
  std::optional<sim::Simulator> built;
  buildSimulator(p, options, built);
  sim::Simulator& simulator = *built;
  simulator.reset(p.initialConfiguration());

  SimResult result;
  result.run_dt = options.dt;
  result.ground_height = simulator.groundHeight();
  result.skipped_meshes = simulator.skippedMeshes();
  const int nc = simulator.contacts();
  for (int i = 0; i < nc; ++i) result.contact_links.push_back(simulator.contactLink(i));

  std::vector<std::string> columns;
  const detail::ProblemColumns problem_columns(p, columns);
  const SimColumns col(model, result.contact_links, options.ft_sensors, columns);

  RunResult& run = result.run;
  run.cycles = p.run().cycles();
  detail::RunRecorder recorder(p, columns, run.cycles, run_options, run);
  run.smoothness = SmoothnessMeter(first_v, nv - first_v);
  result.max_slip_mm.setZero(nc);
  result.lift_off_cycles.setZero(nc);
  result.max_tracking.setZero(nv);

  Eigen::VectorXd q_ref = p.initialConfiguration(), v = Eigen::VectorXd::Zero(nv), row(columns.size());
  Eigen::VectorXd q_model(nq), tracking(nv), v_measured = Eigen::VectorXd::Zero(nv);
  // Inverse dynamics: x = [q̈ ; wrenches] and the torques it asks of the motors (the base's six entries 0).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(id ? p.autoStack().n() : 0), tau = Eigen::VectorXd::Zero(nv);
  std::optional<dynamics::InverseDynamics> inverse_dynamics;
  if (id) {
    inverse_dynamics.emplace(p.modelPtr(), p.contacts());
    result.max_tracking.resize(0);  // no servo reference to track
  }
  TimeStats solve_times(run.cycles), cycle_times(run.cycles);
  ContactWatch contacts(simulator);
  const FallWatch falls(simulator, model.isFloatingBase());
  const double dt = options.dt;
  const bool measured = settings.model_state == SimSettings::ModelState::Measured;

  for (int k = 0; k < run.cycles; ++k) {
    const double t = k * dt;
    const auto c0 = std::chrono::steady_clock::now();
    // sense, update
    q_model = measured ? simulator.q() : q_ref;
    v_measured = simulator.v();
    p.setTime(t);
    model.setJointPosition(q_model);
    model.setJointVelocity(measured ? v_measured : v);
    model.update();  // once per cycle: the sensors and the stack read the same state
    if (measurements.any())  // the sensors: force-torque at the admittance tasks' links, the servo torques
      measurements.readSimulator(simulator);
    // the cycle: the stack, the solve, the safe fallback on a failure, the after-solve hooks
    const auto solve = detail::stepAndRecord(p, t, id ? x : v, run, solve_times, !id);
    // act
    if (id) {
      inverse_dynamics->compute(x.head(nv), x.tail(x.size() - nv));
      tau.tail(inverse_dynamics->torques().size()) = inverse_dynamics->torques();
      simulator.setTorque(tau);
      run.smoothness.add(v_measured);  // the robot's own motion: |Δv| per cycle and its chatter
    } else {
      simulator.setReference(q_ref, v);
    }
    measurements.applyTo(simulator, t);
    const auto s0 = std::chrono::steady_clock::now();
    bool stop = false;
    try {
      simulator.step();
    } catch (const sim::SimulationError& e) {
      result.error = e.what();
      stop = true;
    }
    const double sim_us = elapsedUs(s0);
    if (!id) model.integrate(q_ref, v, dt, q_ref);
    // The servo reference stays within the URDF's position limits, as a joint controller keeps it: with
    // the model at the measured state, the servo's lag would otherwise let the integrated reference run
    // past a limit by the tracking error.
    for (int i = first_q; i < nq; ++i) q_ref[i] = std::clamp(q_ref[i], model.qMin()[i], model.qMax()[i]);
    cycle_times.add(elapsedUs(c0));

    // log (the measured state at the start of the cycle: what the controller saw)
    problem_columns.fill(row, t, q_model, id ? v_measured : v, id ? x : v, solve);
    if (!id) row.segment(col.ref, nq - first_q) = q_ref.tail(nq - first_q);  // (inverse dynamics: none, NaN)
    row.segment(col.tau, nv - first_v) = simulator.jointTorque().tail(nv - first_v);
    if (!id) {
      model.difference(q_ref, simulator.q(), tracking);
      for (int i = first_v; i < nv; ++i) result.max_tracking[i] = std::max(result.max_tracking[i], std::abs(tracking[i]));
    }
    contacts.observe(k, simulator, col.contact, row, result);
    for (int i = 0; i < simulator.forceTorqueSensors(); ++i) row.segment<6>(col.ft + 6 * i) = simulator.forceTorque(i);
    row[col.sim] = sim_us;
    recorder.append(k, row);

    if (!result.fell && result.error.empty()) {
      if (std::string why = falls.check(simulator, settings); !why.empty()) {
        result.fell = true;
        result.fall_time = simulator.time();
        result.fall_reason = std::move(why);
        stop = stop || settings.stop_on_fall;
      }
    }
    if (run_options.progress) run_options.progress(k + 1, run.cycles);
    if (run_options.stop && run_options.stop->load()) {
      run.interrupted = true;
      break;
    }
    if (stop) break;
  }
  recorder.finish();
  run.q_final = simulator.q();
  run.total_us = solve_times.total();
  run.max_us = solve_times.max();
  run.median_us = solve_times.median();
  result.median_cycle_us = cycle_times.median();
  result.mean_cycle_us = cycle_times.mean();
  return result;
}

std::string summarizeSimulation(const LoadedProblem& p, const SimResult& r) {
  std::ostringstream out;
  char line[320];
  std::string run = summarize(p, r.run);
  // mot run's summary says "velocity problem"; this one is in physics.
  if (const auto at = run.find(" problem, "); at != std::string::npos) run.replace(at, 10, " problem in MuJoCo, ");
  out << run;
  const long long logged = r.run.rows;
  char ground[64];
  if (sim::hasGround(p.sim().options.world, p.model().isFloatingBase()))
    std::snprintf(ground, sizeof ground, "ground at z = %.4f m", r.ground_height);
  else
    std::snprintf(ground, sizeof ground, "no ground (%s)", p.model().isFloatingBase() ? "world.ground: false" : "a fixed base");
  const std::string skipped =
      r.skipped_meshes ? ", " + std::to_string(r.skipped_meshes) + " mesh collisions skipped (their files absent)" : "";
  std::snprintf(line, sizeof line, "  simulated   %lld of %d cycles, %s, model from the %s state%s\n", logged, r.run.cycles, ground,
                p.sim().model_state == SimSettings::ModelState::Measured ? "measured" : "reference", skipped.c_str());
  out << line;
  if (!r.error.empty()) out << "  ** STOPPED: " << r.error << " **\n";
  if (p.model().isFloatingBase()) {
    if (r.fell)
      std::snprintf(line, sizeof line, "  fall        ** FELL at t = %.3f s: %s **\n", r.fall_time, r.fall_reason.c_str());
    else
      std::snprintf(line, sizeof line, "  fall        none (base above %.0f%% of its initial height, tilt below %.2f rad)\n",
                    100 * p.sim().fall_height_ratio, p.sim().fall_tilt);
    out << line;
  }
  for (std::size_t i = 0; i < r.contact_links.size(); ++i) {
    std::snprintf(line, sizeof line, "  contact     %-10s max slip %.3f mm, lift-off %d cycles\n", r.contact_links[i].c_str(),
                  r.max_slip_mm[static_cast<Eigen::Index>(i)], r.lift_off_cycles[static_cast<Eigen::Index>(i)]);
    out << line;
  }
  if (r.max_tracking.size() > 0) {
    // The worst joints by their largest |q_ref − q| over the run.
    const auto names = coordinateNames(p.model(), true);
    std::vector<Eigen::Index> order(static_cast<std::size_t>(r.max_tracking.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return r.max_tracking[a] > r.max_tracking[b]; });
    out << "  tracking    worst |q_ref - q| per joint:";
    for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()); ++k) {
      std::snprintf(line, sizeof line, " %s %.3g rad%s", names[static_cast<std::size_t>(order[k])].substr(2).c_str(),
                    r.max_tracking[order[k]], k + 1 < std::min<std::size_t>(5, order.size()) ? "," : "");
      out << line;
    }
    out << "\n";
  }
  std::snprintf(line, sizeof line, "  real time   %.2fx (simulator step + controller: median %.1f us, mean %.1f us per %.0f us cycle)\n",
                r.realTimeFactor(), r.median_cycle_us, r.mean_cycle_us, r.run_dt * 1e6);
  out << line;
  return out.str();
}

}  // namespace mot::io
