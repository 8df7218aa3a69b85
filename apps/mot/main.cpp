// The `mot` command (every subcommand has --help; `mot --version`):
//   mot info MODEL [--srdf SRDF] [--floating-base]   model summary and the time of one model update
//   mot solve FILE.yaml [--solver iHQP|eHQP] [--stack EXPR]
//        one solve at the file's initial configuration; prints JSON (mot/io/solve_json.h)
//   mot run FILE.yaml --out DIR [--mat] [--solver ...] [--stack ...] [--joints J1,J2] [--no-plot] [--html]
//        velocity problem: the closed-loop kinematic run of the file's `run` section; writes
//          DIR/<stem>.csv (the log, columns in mot/io/run.h, streamed as the run goes: a failing run keeps its
//          rows so far), DIR/<stem>_joints.csv (limits),
//          DIR/<stem>.mat with --mat (struct `log`), DIR/<stem>_q.png and DIR/<stem>_tasks.png (plots, when
//          /usr/bin/python3 has matplotlib), and prints a one-screen summary; a progress bar on a terminal's
//          stderr once the run has taken more than a second; with --html, DIR/<stem>.html, the 3-D replay in
//          one self-contained page (mot/io/replay.h; the plots show the --joints).
//        inverse-dynamics problem: the same, on the ideal robot (v += q̈ dt; mot/io/run.h).
//        force problem: one solve; writes DIR/<stem>_wrenches.csv (and .mat with --mat, the one-frame replay
//        with --html) and prints the table.
//   mot sim FILE.yaml --out DIR [--mat] [--solver ...] [--stack ...] [--joints J1,J2] [--no-plot] [--html]
//        velocity or inverse-dynamics problem (torque motors) in MuJoCo's physics (the file's sim and world
//        sections; mot/io/sim_run.h): the same files as mot run (the log has the simulator's columns too) and a
//        summary with falls, slip, lift-off, tracking and the real-time factor. A diverging simulation or a
//        fall stops it, keeping the log.
//   mot schema
//        every task and constraint type a problem file may name, with its keys, as Markdown (mot/io/schema.h;
//        docs/problem_file_types.md is its output)
// One file per subcommand (command.h). share/mot (plot script, replay viewer): outputs.h, shareDir.
// Exit status: 0 success, 1 error (message on stderr; also a --mat too large for a level-5 .mat, after every
// other file is written), 2 usage (the bad option named, with the valid values), 3 a solve did not return
// Optimal, 4 the simulation diverged or the robot fell, 128 + N ended by signal N (its files written).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command.h"
#include "mot/common/names.h"
#include "mot/io/schema.h"
#include "mot/solvers/make_solver.h"
#include "outputs.h"

namespace {

using mot::app::ProblemArgs;

// An existing file, or what is there instead: "no such file 'x.yaml'; did you mean 'squat.yaml'?" from the
// names in its folder (or "no such folder" for a missing folder).
CLI::Validator existingFile() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        namespace fs = std::filesystem;
        std::error_code ec;
        if (fs::is_regular_file(path, ec)) return "";
        if (fs::is_directory(path, ec)) return "'" + path + "' is a folder, not a file";
        const fs::path p(path), folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
        if (!fs::is_directory(folder, ec)) return "no such folder '" + folder.string() + "' (for '" + path + "')";
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(folder, ec))
          if (entry.is_regular_file(ec)) names.push_back(entry.path().filename().string());
        return mot::unknownNameMessage(p.filename().string(), names, "file") + " (in " + folder.string() + ")";
      },
      "FILE");
}

// One of the solvers' names (mot/solvers/make_solver.h), or the closest ones.
CLI::Validator solverName() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        const auto& known = mot::solvers::solverNames();
        for (const auto& k : known)
          if (k == name) return "";
        std::string valid;
        for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + k;
        return "unknown solver '" + name + "'; did you mean '" + mot::closestNames(name, known, 1).front() +
               "'? (the solvers: " + valid + ")";
      },
      "iHQP|eHQP");
}

// FILE and the options solve, run and sim share; `outputs`: run's and sim's.
CLI::App* problemCommand(CLI::App& app, const char* name, const char* what, ProblemArgs& a, bool outputs) {
  CLI::App* c = app.add_subcommand(name, what);
  c->add_option("file", a.file, "the problem file (mot/io/problem_file.h)")->required()->check(existingFile());
  c->add_option_function<std::string>("--solver", [&a](const std::string& s) { a.overrides.solver = s; },
                                       "the solver instead of the file's")
      ->check(solverName());
  c->add_option_function<std::string>("--stack", [&a](const std::string& s) { a.overrides.stack = s; },
                                       "the stack expression instead of the file's");
  if (outputs) {
    c->add_option("--out", a.out, "the folder of the files written")->required();
    c->add_flag("--mat", a.mat, "also the log as a MATLAB .mat (struct `log`)");
    c->add_flag("--html", a.html, "also the 3-D replay, one self-contained page");
    c->add_flag("!--no-plot", a.plot, "no plots");
    c->add_option("--joints", a.joints, "the joints the plots and the replay show, J1,J2,...");
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("MoT: tasks and constraints at priority levels, solved every control cycle", "mot");
  app.set_version_flag("--version", "mot " MOT_VERSION);
  app.require_subcommand(1);
  app.footer("data files (plot script, replay viewer): " + mot::app::shareDir().string());

  std::string model_path;
  mot::model::LoadOptions load;
  CLI::App* info = app.add_subcommand("info", "a model's summary and the time of one model update");
  info->add_option("model", model_path, "a URDF, or an MJCF .xml")->required()->check(existingFile());
  info->add_option("--srdf", load.srdf_path, "its SRDF")->check(existingFile());
  info->add_flag("--floating-base", load.floating_base, "a free joint at the root (when the URDF has none)");

  ProblemArgs solve_args, run_args, sim_args;
  CLI::App* solve = problemCommand(app, "solve", "one solve at the file's initial configuration, as JSON", solve_args, false);
  CLI::App* run = problemCommand(app, "run", "the file's closed-loop run on the ideal robot", run_args, true);
  CLI::App* sim = problemCommand(app, "sim", "the file's closed loop in MuJoCo's physics", sim_args, true);
  CLI::App* schema = app.add_subcommand("schema", "every task and constraint type of a problem file, as Markdown");

  // A first word that is no subcommand: named, with the closest (CLI11 would only say one is required).
  if (argc == 1) {
    std::cerr << app.help();
    return 2;
  }
  std::vector<std::string> names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(c->get_name());
  if (argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    std::cerr << "mot: " << mot::unknownNameMessage(argv[1], names, "command") << "\nRun with --help for more information.\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help, the version, or "<the option>: <what is wrong>"
    return code == 0 ? 0 : 2;
  }
  try {
    if (info->parsed()) return mot::app::info(model_path, load);
    if (solve->parsed()) return mot::app::solve(solve_args);
    if (run->parsed()) return mot::app::run(run_args);
    if (sim->parsed()) return mot::app::simulate(sim_args);
    if (schema->parsed()) {
      std::cout << mot::io::schemaMarkdown();
      return 0;
    }
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mot: " << e.what() << "\n";
    return 1;
  }
}
