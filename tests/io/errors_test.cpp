// The problem-file loader rejects bad files with FILE, LINE and KEY in the message (mot::io::FileError).
#include <gtest/gtest.h>

#include "io_test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace {

using mot::io::FileError;
using mot::io::testing::writeYaml;

// Loads `path`, expecting a FileError; returns it.
FileError loadError(const std::string& path) {
  try {
    mot::io::loadProblem(path);
  } catch (const FileError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a FileError, got: " << e.what();
    throw;
  }
  ADD_FAILURE() << path << " loaded without error";
  throw std::logic_error("no error");
}

void expectWhere(const FileError& e, const std::string& path, int line, const std::string& key) {
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  const std::string what = e.what();
  EXPECT_NE(what.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << what;
  EXPECT_NE(what.find(key), std::string::npos) << what;
}

TEST(ProblemFileErrors, UnknownTaskType) {
  const auto path = writeYaml("unknown_type.yaml", R"(model:
  urdf: @COMAN@
tasks:
  LFoot: {type: Cartesain, link: l_sole}
stack: "LFoot"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 4, "tasks.LFoot.type");
  EXPECT_NE(std::string(e.what()).find("unknown velocity task type 'Cartesain'; did you mean 'Cartesian'"),
            std::string::npos)
      << e.what();
}

TEST(ProblemFileErrors, UnknownLink) {
  const auto path = writeYaml("unknown_link.yaml", R"(model:
  urdf: @COMAN@
tasks:
  Posture: {type: Postural}
  LFoot:
    type: Cartesian
    link: l_sol
stack: "LFoot / Posture"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 7, "tasks.LFoot.link");
  EXPECT_EQ(e.column(), 11);
  EXPECT_NE(std::string(e.what()).find("unknown link 'l_sol'; did you mean 'l_sole'"), std::string::npos) << e.what();
}

TEST(ProblemFileErrors, StackSyntaxError) {
  const auto path = writeYaml("stack_syntax.yaml", R"(model:
  urdf: @COMAN@
tasks:
  LFoot: {type: Cartesian, link: l_sole}
  RFoot: {type: Cartesian, link: r_sole}
stack: "(LFoot + RFoot / LFoot"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 6, "stack");
  // The expression ends at its column 23; the file column adds `stack: "` (8 characters).
  EXPECT_EQ(e.column(), 8 + 23);
  EXPECT_NE(std::string(e.what()).find("expected ')' to close the '(' at column 1"), std::string::npos) << e.what();
}

TEST(ProblemFileErrors, StackUndefinedName) {
  const auto path = writeYaml("stack_name.yaml", R"(model:
  urdf: @COMAN@
tasks:
  LFoot: {type: Cartesian, link: l_sole}
  Posture: {type: Postural}
constraints:
  JointLimits: {type: JointLimits, dt: 0.001}
stack: "LFoot / Postur << JointLimits"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 8, "stack");
  EXPECT_EQ(e.column(), 8 + 9);
  EXPECT_NE(std::string(e.what()).find("unknown task or constraint 'Postur'; did you mean 'Posture'"),
            std::string::npos)
      << e.what();
}

TEST(ProblemFileErrors, WrongSizedVector) {
  const auto path = writeYaml("wrong_size.yaml", R"(model:
  urdf: @COMAN@
tasks:
  CoM: {type: CoM, lambda: 10, reference: [0.0, 0.1]}
stack: "CoM"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 4, "tasks.CoM.reference");
  EXPECT_NE(std::string(e.what()).find("expected 3 numbers, got 2"), std::string::npos) << e.what();
}

TEST(ProblemFileErrors, MissingModelFile) {
  const auto path = writeYaml("missing_model.yaml", R"(model:
  urdf: no_such_robot.urdf
tasks:
  CoM: {type: CoM}
stack: "CoM"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 2, "model.urdf");
  EXPECT_NE(std::string(e.what()).find("model file not found"), std::string::npos) << e.what();
  // Resolved relative to the YAML file's folder.
  EXPECT_NE(std::string(e.what()).find((std::filesystem::path(path).parent_path() / "no_such_robot.urdf").string()),
            std::string::npos)
      << e.what();
}

TEST(ProblemFileErrors, UnknownKeySuggestsTheClosest) {
  const auto path = writeYaml("unknown_key.yaml", R"(model:
  urdf: @COMAN@
tasks:
  CoM: {type: CoM, lamda: 10}
stack: "CoM"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 4, "tasks.CoM.lamda");
  EXPECT_NE(std::string(e.what()).find("did you mean 'lambda'"), std::string::npos) << e.what();
}

TEST(ProblemFileErrors, ConstraintLeftOfPriority) {
  const auto path = writeYaml("stack_kinds.yaml", R"(model:
  urdf: @COMAN@
tasks:
  CoM: {type: CoM}
constraints:
  VelocityLimits: {type: VelocityLimits}
stack: "VelocityLimits / CoM"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 7, "stack");
  EXPECT_NE(std::string(e.what()).find("'/' orders tasks"), std::string::npos) << e.what();
}

TEST(ProblemFileErrors, UnreadableFileAndYamlSyntax) {
  EXPECT_THROW(mot::io::loadProblem(::testing::TempDir() + "does_not_exist.yaml"), FileError);
  const auto path = writeYaml("bad_yaml.yaml", "model:\n  urdf: [unclosed\ntasks: {}\n");
  const FileError e = loadError(path);
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
}


// A count is a whole number in its range: max_iterations −5 and 1e20 (an overflowing double → int cast, undefined
// behaviour) both ran as IterationLimit every cycle.
TEST(ProblemFileErrors, CountsAreWholeNumbersInTheirRange) {
  for (const std::string value : {"-5", "1e20", "2.5", "0"}) {
    const auto path = writeYaml("max_iterations.yaml", "model:\n  urdf: @COMAN@\ntasks:\n  Posture: {type: Postural}\n"
                                                       "stack: \"Posture\"\nsolver: {type: iHQP, max_iterations: " +
                                                           value + "}\n");
    const FileError e = loadError(path);
    expectWhere(e, path, 6, "solver.max_iterations");
    EXPECT_NE(std::string(e.what()).find("whole number in [1, "), std::string::npos) << e.what();
  }
  const auto ok = writeYaml("max_iterations_ok.yaml", "model:\n  urdf: @COMAN@\ntasks:\n  Posture: {type: Postural}\n"
                                                      "stack: \"Posture\"\nsolver: {type: iHQP, max_iterations: 50}\n");
  EXPECT_NO_THROW(mot::io::loadProblem(ok));
}

// λ is read by velocity tasks only: on an acceleration or a force task it was accepted and ignored (Optimal, rc 0).
TEST(ProblemFileErrors, LambdaOutsideTheVelocityFamilyIsRefused) {
  const auto acceleration = writeYaml("lambda_acceleration.yaml", R"(model:
  urdf: @COMAN@
variables: inverse_dynamics
contacts: {links: [l_sole, r_sole]}
tasks:
  Posture: {type: Postural, kp: 100, lambda: 12345}
stack: "Posture"
)");
  const FileError a = loadError(acceleration);
  expectWhere(a, acceleration, 6, "tasks.Posture.lambda");
  EXPECT_NE(std::string(a.what()).find("kp"), std::string::npos) << a.what();
  const auto force = writeYaml("lambda_force.yaml", R"(model:
  urdf: @COMAN@
contacts: {links: [l_sole, r_sole], type: surface}
tasks:
  CoM: {type: CoM, lambda: 5}
stack: "CoM"
)");
  expectWhere(loadError(force), force, 5, "tasks.CoM.lambda");
}

}  // namespace

// An absurd run length is refused by name (a regression: `duration: 1e9` reached std::vector::reserve and
// printed the library's "vector::reserve"): more cycles than the loop's counter holds (2e9). Logs stream to disk
// (mot/io/run.h), so a long run is no longer refused for its log's size: 1e8 cycles of the squat (formerly
// "GiB in memory") and a 1e9 s run at dt = 1 s start (stopped here after a few cycles).
TEST(ProblemFileErrors, AbsurdRunLengthsAreNamed) {
  const std::string huge = writeYaml("huge_run.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 1e9"}}));
  try {
    mot::io::loadProblem(huge);
    FAIL();
  } catch (const mot::io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("run.duration: duration / dt = 1e+12 cycles"), std::string::npos) << e.what();
  }
  struct Stop {};
  for (const auto& [name, edit] : std::vector<std::pair<std::string, std::pair<std::string, std::string>>>{
           {"long_run.yaml", {"duration: 5", "duration: 1e5"}},
           {"long_dt_run.yaml", {"dt: 0.001\n  duration: 5", "dt: 1\n  duration: 1e9"}}}) {
    auto p = mot::io::loadProblem(writeYaml(name, mot::testing::exampleText("squat.yaml", {edit})));
    EXPECT_GT(p.run().cycles(), 99999999) << name;
    mot::io::RunOptions options;
    options.progress = [](int done, int) {
      if (done == 3) throw Stop{};
    };
    EXPECT_THROW(mot::io::runClosedLoop(p, options), Stop) << name;
  }
}

TEST(ProblemFileErrors, AdmittanceTasksNameTheirBadInput) {
  const std::string head = "model:\n  urdf: @COMAN@\n  srdf: @COMAN_SRDF@\ntasks:\n";
  {  // an unknown sensor: the group's closest names
    const auto path = writeYaml("adm_sensor.yaml", head + R"(  Hand: {type: CartesianAdmittance, link: l_wrist, sensor: l_arm_fx, compliance: [1, 1, 1, 0, 0, 0]}
stack: "Hand"
run: {dt: 0.001}
)");
    const FileError e = loadError(path);
    expectWhere(e, path, 5, "tasks.Hand.sensor");
    EXPECT_NE(std::string(e.what()).find("did you mean 'l_arm_ft'"), std::string::npos) << e.what();
  }
  {  // a link that is not one of the SRDF's sensors
    const auto path = writeYaml("adm_not_sensor.yaml", head + R"(  Hand: {type: CartesianAdmittance, link: l_wrist, sensor: LForearm, compliance: [1, 1, 1, 0, 0, 0]}
stack: "Hand"
run: {dt: 0.001}
)");
    const FileError e = loadError(path);
    expectWhere(e, path, 5, "tasks.Hand.sensor");
    EXPECT_NE(std::string(e.what()).find("force_torque_sensors"), std::string::npos) << e.what();
  }
  {  // a negative compliance
    const auto path = writeYaml("adm_negative.yaml", head + R"(  Hand: {type: CartesianAdmittance, link: l_wrist, sensor: l_arm_ft,
         compliance: [1, -1, 1, 0, 0, 0]}
stack: "Hand"
run: {dt: 0.001}
)");
    const FileError e = loadError(path);
    expectWhere(e, path, 6, "tasks.Hand.compliance");
    EXPECT_NE(std::string(e.what()).find(">= 0"), std::string::npos) << e.what();
  }
  {  // JointAdmittance: an unknown joint in the compliance
    const auto path = writeYaml("adm_joint.yaml", head + R"(  Arm: {type: JointAdmittance, compliance: {LElbjj: 0.1}}
stack: "Arm"
run: {dt: 0.001}
)");
    const FileError e = loadError(path);
    expectWhere(e, path, 5, "tasks.Arm.compliance.LElbjj");
    EXPECT_NE(std::string(e.what()).find("did you mean 'LElbj'"), std::string::npos) << e.what();
  }
  {  // an external wrench on a link the model lacks
    const auto path = writeYaml("adm_wrench.yaml", head + R"(  Arm: {type: JointAdmittance, compliance: 0.1}
stack: "Arm"
run:
  dt: 0.001
  external_wrenches:
    - {link: l_arm_fx, force: [1, 0, 0]}
)");
    const FileError e = loadError(path);
    expectWhere(e, path, 10, "run.external_wrenches[0].link");
  }
}

TEST(ProblemFileErrors, TorqueLimitsNameTheirBadInput) {
  const std::string head = "model:\n  urdf: @COMAN@\ntasks:\n  Posture: {type: Postural}\nconstraints:\n";
  {
    const auto path = writeYaml("tl_scale.yaml", head + "  Torque: {type: TorqueLimits, scale: -1}\nstack: \"Posture << Torque\"\nrun: {dt: 0.001}\n");
    const FileError e = loadError(path);
    expectWhere(e, path, 6, "constraints.Torque.scale");
  }
  {
    const auto path = writeYaml("tl_link.yaml", head + "  Torque: {type: TorqueLimits, links: [l_sol]}\nstack: \"Posture << Torque\"\nrun: {dt: 0.001}\n");
    const FileError e = loadError(path);
    expectWhere(e, path, 6, "constraints.Torque.links[0]");
    EXPECT_NE(std::string(e.what()).find("l_sole"), std::string::npos) << e.what();
  }
  {
    const auto path = writeYaml("tl_joint.yaml", head + "  Torque: {type: TorqueLimits, limits: {LKneeSagg: 10}}\nstack: \"Posture << Torque\"\nrun: {dt: 0.001}\n");
    const FileError e = loadError(path);
    expectWhere(e, path, 6, "constraints.Torque.limits.LKneeSagg");
    EXPECT_NE(std::string(e.what()).find("LKneeSag"), std::string::npos) << e.what();
  }
}

// yaml-cpp keeps the first of two equal keys: both refused, at the second, with the first's line. Two tasks
// of one name were silently one.
TEST(ProblemFileErrors, DuplicateKeysAreRefused) {
  const auto path = writeYaml("duplicate_task.yaml", R"(model:
  urdf: @COMAN@
tasks:
  Posture: {type: Postural, lambda: 1}
  Posture: {type: Postural, lambda: 2}
stack: "Posture"
)");
  const FileError e = loadError(path);
  expectWhere(e, path, 5, "tasks.Posture");
  EXPECT_NE(std::string(e.what()).find("appears twice in this map (first at line 4)"), std::string::npos) << e.what();
  const auto flow = writeYaml("duplicate_flow.yaml", R"(model:
  urdf: @COMAN@
tasks:
  Posture: {type: Postural}
stack: "Posture"
solver: {type: iHQP, regularization: 1e-300, regularization: 1e-12}
)");
  expectWhere(loadError(flow), flow, 6, "solver.regularization");
}

// ±∞ and numbers whose square overflows are refused like NaN, at their key: they reached the solver as
// InvalidProblem every cycle with no key named, or a broken result with rc 0.
TEST(ProblemFileErrors, InfiniteAndHugeNumbersAreRefusedAtTheirKey) {
  struct Case {
    std::string text, key, found;
    int line;
  };
  const std::vector<Case> cases = {
      {"  initial_configuration: {LKneeSag: .inf}\n", "model.initial_configuration.LKneeSag", "not finite", 3},
      {"  initial_configuration: {LKneeSag: -1e308}\n", "model.initial_configuration.LKneeSag", "too large", 3},
  };
  for (const auto& c : cases) {
    const auto path = writeYaml("infinite.yaml", "model:\n  urdf: @COMAN@\n" + c.text +
                                                     "tasks:\n  Posture: {type: Postural}\nstack: \"Posture\"\n");
    const FileError e = loadError(path);
    expectWhere(e, path, c.line, c.key);
    EXPECT_NE(std::string(e.what()).find(c.found), std::string::npos) << e.what();
  }
  const auto reference = writeYaml("infinite_reference.yaml", R"(model:
  urdf: @COMAN@
tasks:
  CoM: {type: CoM, reference: [0, 0, .inf]}
stack: "CoM"
)");
  expectWhere(loadError(reference), reference, 4, "tasks.CoM.reference[2]");
  const auto box = writeYaml("infinite_box.yaml", R"(model:
  urdf: @COMAN@
tasks:
  Posture: {type: Postural}
stack: "Posture"
world:
  boxes:
    - {name: rock, size: [0.1, 0.1, 0.1], position: [1e200, 0, 0]}
)");
  const FileError b = loadError(box);
  EXPECT_EQ(b.line(), 8) << b.what();
  EXPECT_NE(std::string(b.what()).find("too large"), std::string::npos) << b.what();
}
