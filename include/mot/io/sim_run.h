#pragma once
// runSimulation: a velocity problem file's controller closing the loop around MuJoCo's physics (mot sim).
// Each control cycle k, t = k·dt (dt = run.dt; the simulator substeps, sim.substeps):
//
//     sense      q_m, v_m ← the simulator (joints and the floating base's free joint)
//     update     model.setJointPosition(q_m) (sim.model_state: measured, the default) or the integrated
//                reference q_ref (reference); p.setTime(t); model.update()
//     solve      v ← p.autoStack().step(p.solver(), v): update, solve, the safe fallback on failure
//     act        the servos track q_ref → q_ref ⊕ v·dt at velocity v over the period;  q_ref ← q_ref ⊕ v·dt
//
// Admittance tasks read, each cycle, the simulator's force-torque sensor at their sensor link
// (CartesianAdmittance) or the servo torques (JointAdmittance); run.external_wrenches are applied to
// MuJoCo's bodies.
// The log has mot run's columns (mot/io/run.h; q_<joint> is the MEASURED configuration, v_<joint> the
// applied IK velocity), then
//     qref_<joint>            the servo reference at the end of the cycle (the IK's integrated output)
//     tau_<joint>             the servo torque (N m), saturated at the URDF effort
//     <link>_fx … _tz         each contact link's simulated wrench (sim.contacts; link frame, at its origin)
//     <link>_contact          1 while the link touches something
//     <link>_slip_mm          horizontal displacement of the link since its contact began (mm)
//     ft_<link>_fx … _tz      each force-torque sensor the admittance tasks read (link frame, at its origin)
//     sim_us                  wall time of the simulator's step, µs
//
// Faults never lose the log: a diverging simulation stops the run at that cycle; the log (and the streamed CSV)
// keeps every row logged before it, with SimResult::error saying when and which joint. A fall (sim.fall) is
// detected and, with `stop`, ends the run the same way.
#include <functional>
#include <string>

#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace mot::io {

struct SimResult {
  RunResult run;             ///< the log, statuses, solve times, smoothness (of the applied v)
  std::string error;         ///< empty, or why the simulation stopped early (divergence)
  bool fell = false;
  double fall_time = 0.0;    ///< s
  std::string fall_reason;
  std::vector<std::string> contact_links;
  Eigen::VectorXd max_slip_mm;      ///< per contact link
  Eigen::VectorXi lift_off_cycles;  ///< per contact link: cycles without contact after touching at t = 0
  Eigen::VectorXd max_tracking;     ///< per velocity coordinate: max |q_ref − q_m| over the run (rad or m)
  double median_cycle_us = 0, mean_cycle_us = 0;  ///< simulator step + controller, per cycle
  double realTimeFactor() const { return median_cycle_us > 0 ? run_dt * 1e6 / median_cycle_us : 0.0; }
  double run_dt = 0.0;
  double ground_height = 0.0;
  int skipped_meshes = 0;
};

/// Throws std::invalid_argument for a force problem or a scene the simulator refuses (named). `progress` as
/// runClosedLoop's.
SimResult runSimulation(LoadedProblem& problem, const std::function<void(int, int)>& progress = {});
/// The log streamed and bounded in memory as runClosedLoop's (mot/io/run.h: RunOptions).
SimResult runSimulation(LoadedProblem& problem, const RunOptions& options);

/// The summary of mot sim: mot run's, plus falls, slip, lift-off, tracking and the real-time factor.
std::string summarizeSimulation(const LoadedProblem& problem, const SimResult& result);

}  // namespace mot::io
