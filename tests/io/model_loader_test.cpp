// LoadOverrides::load_model: loadProblem asks it, not model::loadModel, for the file's model, with the resolved
// path and options; a clone of an already loaded model gives the same problem.
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"

namespace {

const std::string kExamples = std::string(MOT_SOURCE_DIR) + "/examples/";

TEST(ProblemFileModelLoader, CalledWithTheResolvedPathAndOptionsAndItsModelIsUsed) {
  const auto reference = mot::io::loadProblem(kExamples + "squat.yaml");
  const auto loaded = mot::model::loadModel(reference.modelPath(), reference.loadOptions());
  int calls = 0;
  mot::io::LoadOverrides overrides;
  overrides.load_model = [&](const std::string& path, const mot::model::LoadOptions& options) {
    ++calls;
    EXPECT_EQ(path, reference.modelPath());
    EXPECT_EQ(options.floating_base, reference.loadOptions().floating_base);
    EXPECT_EQ(options.srdf_path, reference.loadOptions().srdf_path);
    return loaded->clone();
  };
  auto p = mot::io::loadProblem(kExamples + "squat.yaml", overrides);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(p.initialConfiguration(), reference.initialConfiguration());
  auto q = mot::io::loadProblem(kExamples + "squat.yaml");
  p.update();
  q.update();
  Eigen::VectorXd x, y;
  ASSERT_EQ(p.solve(x), mot::solvers::Status::Optimal);
  ASSERT_EQ(q.solve(y), mot::solvers::Status::Optimal);
  EXPECT_EQ(x, y);  // the same problem, bitwise
}

TEST(ProblemFileModelLoader, ANullModelIsAFileError) {
  mot::io::LoadOverrides overrides;
  overrides.load_model = [](const std::string&, const mot::model::LoadOptions&) {
    return std::shared_ptr<mot::model::ModelInterface>();
  };
  EXPECT_THROW(mot::io::loadProblem(kExamples + "squat.yaml", overrides), mot::io::FileError);
}

}  // namespace
