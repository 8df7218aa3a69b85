// The replay's data (mot/io/replay.h) against the run it replays, and the page writer; `mot run --html`.
// The page in a real browser is tests/browser/replay_test.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/io_test_utils.h"
#include "mot/io/replay.h"
#include "mot/io/run.h"

namespace {

using json = nlohmann::json;
using mot::io::testing::runCommand;
using mot::io::testing::writeYaml;

const std::string kApp = MOT_APP;

int linkIndex(const json& data, const std::string& name) {
  for (std::size_t i = 0; i < data["links"].size(); ++i)
    if (data["links"][i]["name"] == name) return static_cast<int>(i);
  return -1;
}

class SquatReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = new std::string(writeYaml("replay_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.25"}})));
    problem_ = new mot::io::LoadedProblem(mot::io::loadProblem(*path_));
    result_ = new mot::io::RunResult(mot::io::runClosedLoop(*problem_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete problem_;
    delete path_;
  }
  static std::string* path_;
  static mot::io::LoadedProblem* problem_;
  static mot::io::RunResult* result_;
};
std::string* SquatReplay::path_ = nullptr;
mot::io::LoadedProblem* SquatReplay::problem_ = nullptr;
mot::io::RunResult* SquatReplay::result_ = nullptr;

TEST_F(SquatReplay, FramesPoseEveryLinkAsTheModelDoesAtTheLoggedConfiguration) {
  const json data = json::parse(mot::io::replayJson(*problem_, result_->log));
  // 251 rows at 1 kHz, 50 frames per second: rows 0, 20, …, 240 and the last one (250).
  ASSERT_EQ(data["t"].size(), 14u);
  EXPECT_DOUBLE_EQ(data["t"][1].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(data["t"][13].get<double>(), 0.25);
  const std::size_t links = data["links"].size();
  ASSERT_EQ(data["poses"].size(), 14u);
  for (const auto& frame : data["poses"]) ASSERT_EQ(frame.size(), 7 * links);

  // The last frame's knee link where the model puts it at the log's last q (to the data's 1e-4 rounding).
  auto model = mot::model::loadModel(problem_->modelPath(), problem_->loadOptions());
  const auto& log = result_->log;
  const auto names = mot::io::coordinateNames(*model, false);
  Eigen::VectorXd q(model->nq());
  for (int i = 0; i < model->nq(); ++i) q[i] = log.at(log.rows() - 1, log.column(names[static_cast<std::size_t>(i)]));
  model->setJointPosition(q);
  model->update();
  for (const std::string link : {"LLowLeg", "r_sole", "l_wrist"}) {
    const int k = linkIndex(data, link);
    ASSERT_GE(k, 0) << link;
    const Eigen::Isometry3d T = model->getPose(link);
    const Eigen::Quaterniond r(T.linear());
    const auto& pose = data["poses"][13];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pose[7 * k + c].get<double>(), T.translation()[c], 6e-5) << link;
    const Eigen::Quaterniond d(pose[7 * k + 3].get<double>(), pose[7 * k + 4].get<double>(), pose[7 * k + 5].get<double>(),
                               pose[7 * k + 6].get<double>());
    EXPECT_GT(std::abs(d.coeffs().dot(r.coeffs())), 1.0 - 1e-6) << link;
  }
}

TEST_F(SquatReplay, DrawsTheUrdfBoxesAndFitsCapsulesElsewhere) {
  const json data = json::parse(mot::io::replayJson(*problem_, result_->log));
  // COMAN's URDF has collision boxes on the feet; the rest is fitted between joint frames.
  int boxes = 0, fitted = 0;
  for (const auto& link : data["links"]) {
    if (link["fitted"].get<bool>()) ++fitted;
    for (const auto& s : link["shapes"]) {
      if (s["type"] == "box" && !link["fitted"].get<bool>()) ++boxes;
      if (s["type"] == "capsule") {
        EXPECT_GT(s["radius"].get<double>(), 0.0);
        EXPECT_GT(s["length"].get<double>(), 0.0);
      }
    }
  }
  EXPECT_GE(boxes, 2);
  EXPECT_GT(fitted, 10);
  const json& thigh = data["links"][static_cast<std::size_t>(linkIndex(data, "LThighLowLeg"))];
  EXPECT_TRUE(thigh["fitted"].get<bool>());
  EXPECT_FALSE(thigh["shapes"].empty());
}

TEST_F(SquatReplay, OverlaysFollowTheLog) {
  const json data = json::parse(mot::io::replayJson(*problem_, result_->log));
  const auto& log = result_->log;
  // CoM and its reference (world, as logged), every frame.
  ASSERT_TRUE(data.contains("com"));
  ASSERT_EQ(data["com"]["pos"].size(), 14u);
  EXPECT_NEAR(data["com"]["ref"][13][2].get<double>(), log.at(log.rows() - 1, log.column("CoM_ref_z")), 6e-5);
  EXPECT_NEAR(data["com"]["pos"][0][0].get<double>(), log.at(0, log.column("CoM_x")), 6e-5);
  // Cartesian targets: the wrists (relative to the Waist, drawn in the world) and the feet; Upright is the
  // Waist's orientation rows only, so it is not a position target.
  std::vector<std::string> targets;
  for (const auto& t : data["targets"]) targets.push_back(t["name"]);
  EXPECT_NE(std::find(targets.begin(), targets.end(), "LWrist"), targets.end());
  EXPECT_NE(std::find(targets.begin(), targets.end(), "LFoot"), targets.end());
  EXPECT_EQ(std::find(targets.begin(), targets.end(), "Upright"), targets.end());
  // The wrist's world target = Waist pose ∘ its logged base-frame reference.
  auto model = mot::model::loadModel(problem_->modelPath(), problem_->loadOptions());
  model->setJointPosition(problem_->initialConfiguration());
  model->update();
  const Eigen::Vector3d ref_base(log.at(0, log.column("LWrist_ref_x")), log.at(0, log.column("LWrist_ref_y")),
                                 log.at(0, log.column("LWrist_ref_z")));
  const Eigen::Vector3d ref_world = model->getPose("Waist") * ref_base;
  for (const auto& t : data["targets"]) {
    if (t["name"] != "LWrist") continue;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(t["ref"][0][c].get<double>(), ref_world[c], 6e-5);
  }
  // The support polygon of the sim section's contacts (both feet, always in contact in a kinematic run):
  // convex, counter-clockwise, and around the CoM of a robot standing still.
  ASSERT_EQ(data["support"].size(), 14u);
  const auto& poly = data["support"][0];
  ASSERT_GE(poly.size(), 4u);
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
  }
  EXPECT_GT(area / 2, 0.01);  // m²: two COMAN feet and the space between
  EXPECT_FALSE(data.contains("wrenches"));  // a kinematic run measures none
  // The world: the ground at the feet's soles.
  ASSERT_EQ(data["world"].size(), 1u);
  EXPECT_EQ(data["world"][0]["type"], "plane");
  EXPECT_NEAR(data["world"][0]["pose"][2].get<double>(), data["support_z"][0].get<double>(), 1e-3);
}

TEST_F(SquatReplay, PlotsTheTaskErrorsAndTheChosenJoints) {
  mot::io::ReplayOptions options;
  options.joints = {"LKneeSag", "RKneeSag"};
  const json data = json::parse(mot::io::replayJson(*problem_, result_->log, options));
  ASSERT_EQ(data["plots"].size(), 2u);
  const auto& errors = data["plots"][0];
  EXPECT_EQ(errors["title"], "task errors");
  EXPECT_EQ(errors["t"].size(), 251u);
  bool com = false;
  for (const auto& s : errors["series"]) com = com || s["name"] == "CoM";
  EXPECT_TRUE(com);
  const auto& joints = data["plots"][1];
  ASSERT_EQ(joints["series"].size(), 2u);
  EXPECT_EQ(joints["series"][0]["name"], "LKneeSag");
  const int iq = problem_->model().jointIndexQ("LKneeSag");
  EXPECT_NEAR(joints["series"][0]["max"].get<double>(), problem_->model().qMax()[iq], 1e-4);
  EXPECT_NEAR(joints["series"][0]["values"][250].get<double>(),
              result_->log.at(250, result_->log.column("q_LKneeSag")), 1e-5);
  // By default: the five joints that came closest to a limit.
  const json automatic = json::parse(mot::io::replayJson(*problem_, result_->log));
  EXPECT_EQ(automatic["plots"][1]["series"].size(), 5u);
  options.joints = {"LKneeSagg"};
  try {
    (void)mot::io::replayJson(*problem_, result_->log, options);
    FAIL() << "an unknown joint was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LKneeSag"), std::string::npos) << e.what();
  }
}

TEST(ForceReplay, DrawsTheSolutionsForcesOnTiltedRocks) {
  auto problem = mot::io::loadProblem(std::string(MOT_SOURCE_DIR) + "/examples/two_rocks.yaml");
  const auto report = mot::io::solveOnce(problem);
  ASSERT_EQ(report.status, mot::solvers::Status::Optimal);
  const json data = json::parse(mot::io::replayJsonForce(problem, report.x));
  ASSERT_EQ(data["t"].size(), 1u);
  ASSERT_EQ(data["wrenches"].size(), 2u);
  const auto& contacts = *problem.contacts();
  for (int i = 0; i < 2; ++i) {
    const auto& w = data["wrenches"][static_cast<std::size_t>(i)];
    EXPECT_EQ(w["link"], contacts.linkName(i));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(w["force"][0][c].get<double>(), report.x[contacts.offset(i) + c], 6e-5);
  }
  // One rock per foot, tilted as the sole (ankle rolls of ±45°): the box's z axis is the sole's normal.
  ASSERT_EQ(data["world"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const auto& pose = data["world"][static_cast<std::size_t>(i)]["pose"];
    const Eigen::Quaterniond r(pose[3].get<double>(), pose[4].get<double>(), pose[5].get<double>(), pose[6].get<double>());
    const Eigen::Vector3d normal = r.normalized() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(std::acos(normal.z()), M_PI / 4, 1e-3);
  }
  EXPECT_THROW((void)mot::io::replayJsonForce(problem, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

class PageWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this fixture in parallel processes, and a shared folder
    // removed by one while the other writes into it made SetUp fail ("Directory not empty").
    dir_ = ::testing::TempDir() + "mot_replay_viewer_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ + "/" + name) << text; }
  std::string dir_;
};

TEST_F(PageWriter, InlinesTheDataAndTheScriptWithoutClosingTheirElements) {
  write("template.html", "<html><script type=\"application/json\" id=\"mot-data\">/*MOT_REPLAY_DATA*/</script>"
                         "<script>/*MOT_VIEWER_JS*/</script></html>");
  write("viewer.js", "var a = '</script>'; var b = x</re/.test(s);");
  const std::string page = dir_ + "/page.html";
  mot::io::writeReplayHtml(page, R"({"title":"a </script><!-- b"})", dir_);
  const std::string html = mot::testing::readText(page);
  EXPECT_NE(html.find(R"({"title":"a <\/script><\u0021-- b"})"), std::string::npos) << html;  // the same JSON string
  EXPECT_NE(html.find("var a = '<\\/script>'; var b = x</re/.test(s);"), std::string::npos) << html;
  EXPECT_EQ(html.find("/*MOT_"), std::string::npos);
  // exactly two closing tags, the template's own
  std::size_t closes = 0;
  for (std::size_t at = html.find("</script"); at != std::string::npos; at = html.find("</script", at + 1)) ++closes;
  EXPECT_EQ(closes, 2u);
}

TEST_F(PageWriter, NamesAMissingAssetOrPlaceholder) {
  try {
    mot::io::writeReplayHtml(dir_ + "/page.html", "{}", dir_ + "/nowhere");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("template.html is missing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/deps.sh"), std::string::npos) << e.what();
  }
  write("template.html", "<script>/*MOT_VIEWER_JS*/</script>");
  write("viewer.js", "");
  try {
    mot::io::writeReplayHtml(dir_ + "/page.html", "{}", dir_);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/*MOT_REPLAY_DATA*/"), std::string::npos) << e.what();
  }
}

TEST(MotCommandHtml, RunAndSimWriteTheReplayNextToTheLogAndKeepTheLogWhenTheViewerIsMissing) {
  const std::string path = writeYaml("html_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.1"}}));
  const std::string out_dir = ::testing::TempDir() + "mot_io_html";
  std::filesystem::remove_all(out_dir);
  int status = 0;
  std::string out = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --html --no-plot 2>&1", status);
  EXPECT_TRUE(status == 0 || status == 3) << out;
  const std::string html = mot::testing::readText(out_dir + "/html_squat.html");
  EXPECT_NE(html.find("id=\"mot-data\""), std::string::npos);
  EXPECT_NE(html.find("\"title\":\"html_squat (mot run, iHQP)\""), std::string::npos);
  EXPECT_GT(html.size(), 300000u);  // the viewer's bundle (three.js) is inside: nothing is fetched at view time
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);

  // mot sim: the measured contact forces and the simulator's ground come along.
  out = runCommand(kApp + " sim '" + path + "' --out '" + out_dir + "/sim' --html --no-plot 2>&1", status);
  EXPECT_TRUE(status == 0 || status == 3) << out;
  const std::string sim_html = mot::testing::readText(out_dir + "/sim/html_squat.html");
  EXPECT_NE(sim_html.find("\"title\":\"html_squat (mot sim, iHQP)\""), std::string::npos);
  EXPECT_NE(sim_html.find("\"wrenches\":[{\"force\""), std::string::npos);

  std::filesystem::remove_all(out_dir);
  out = runCommand("MOT_SHARE_DIR=/nonexistent " + kApp + " run '" + path + "' --out '" + out_dir + "' --html --no-plot 2>&1", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("replay viewer's template.html is missing (/nonexistent/viewer/template.html)"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/html_squat.csv")) << "the log is kept";
}

}  // namespace
