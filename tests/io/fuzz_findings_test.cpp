// Regressions of inputs the libFuzzer harnesses (tests/fuzz) found in mot::io: each one is the minimal input
// and the named error it must now give.
#include <gtest/gtest.h>

#include <string>

#include "io_test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/stack_expression.h"

namespace {

using mot::io::ExpressionError;
using mot::io::parseStackExpression;

// Throws ExpressionError; returns its message.
std::string expressionError(const std::string& text) {
  try {
    parseStackExpression(text);
  } catch (const ExpressionError& e) {
    return e.what();
  }
  ADD_FAILURE() << "'" << text << "' parsed";
  return "";
}

// fuzz_stack_expression: "21e309 * (LFits)" parsed, with an infinite weight, and printed back as "inf * LFits",
// which does not parse. Out-of-range and hexadecimal literals are now refused by name.
TEST(FuzzFindings, StackExpressionNumberOutOfRange) {
  EXPECT_EQ(expressionError("21e309 * (LFits)"), "column 1: number '21e309' is out of range");
  EXPECT_EQ(expressionError("A / 1e999 * B"), "column 5: number '1e999' is out of range");
  EXPECT_EQ(expressionError("0x1p3 * A"), "column 1: malformed number '0x1p3'");
  EXPECT_EQ(parseStackExpression("1e-400 * A")->toString(), "0 * A");  // an underflow is a zero weight
}

// fuzz_problem_file: a model path with a component longer than the system allows (ENAMETOOLONG) made
// std::filesystem::is_regular_file throw filesystem_error out of loadProblem, a raw library message.
TEST(FuzzFindings, ModelPathTooLongIsNotFound) {
  const std::string path = mot::io::testing::writeYaml("long_name.yaml", "model:\n  urdf: " + std::string(300, 'a') +
                                                                            ".urdf\ntasks: {}\nstack: A\n");
  try {
    mot::io::loadProblem(path);
    FAIL() << "loaded";
  } catch (const mot::io::FileError& e) {
    EXPECT_EQ(e.key(), "model.urdf");
    EXPECT_NE(std::string(e.what()).find("model file not found"), std::string::npos) << e.what();
  }
}

}  // namespace
