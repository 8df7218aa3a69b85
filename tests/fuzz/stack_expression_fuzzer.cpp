// libFuzzer harness of the stack-expression parser (mot/io/stack_expression.h).
//
// Input: the text of an expression. Asserts:
//  - parseStackExpression either returns a tree or throws mot::io::ExpressionError, whose column lies in
//    [1, length + 1] (a column past the text would point the YAML loader's caret nowhere);
//  - the tree's fully parenthesised text parses again to the same text (toString is a fixed point);
//  - buildStack with a few symbols (the names of examples/*.yaml: tasks and constraints on 3 variables) either
//    returns a Stack or throws ExpressionError, and an AutoStack made from that Stack updates (what
//    loadProblem does next); any other exception or a crash is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "mot/constraints/constant.h"
#include "mot/io/stack_expression.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/constant.h"

namespace {

[[noreturn]] void fail(const std::string& what, std::string_view text) {
  std::fprintf(stderr, "%s\n  expression: '%.*s'\n", what.c_str(), static_cast<int>(text.size()), text.data());
  std::abort();
}

// Fresh symbols per input: an evaluation may aggregate, scale or attach to them (a task is shared by the
// stacks made from it), and a finding must not depend on the inputs before it.
mot::io::StackSymbols makeSymbols() {
  mot::io::StackSymbols s;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3);
  for (const char* name : {"LFoot", "RFoot", "Upright", "CoM", "LWrist", "RWrist", "LHand", "Posture", "Smooth"})
    s.tasks.emplace(name, std::make_shared<mot::tasks::Constant>(name, A, b));
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(3), hi = Eigen::VectorXd::Ones(3);
  for (const char* name : {"JointLimits", "VelocityLimits", "AccelerationLimits", "FrictionCones"})
    s.constraints.emplace(name, std::make_shared<mot::constraints::Constant>(name, lo, hi));
  for (const char* name : {"SelfCollision", "WrenchLimits"})
    s.constraints.emplace(name, std::make_shared<mot::constraints::Constant>(name, A, lo, hi));
  return s;
}

void checkColumn(const mot::io::ExpressionError& e, std::string_view text) {
  if (e.column() < 1 || e.column() > static_cast<int>(text.size()) + 1)
    fail("ExpressionError at column " + std::to_string(e.column()) + " outside the text: " + e.what(), text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto tree = mot::io::parseStackExpression(text);
    const std::string printed = tree->toString();
    try {
      const std::string again = mot::io::parseStackExpression(printed)->toString();
      if (again != printed) fail("toString is not a fixed point: '" + printed + "' reparses as '" + again + "'", text);
    } catch (const mot::io::ExpressionError& e) {
      fail("toString's text '" + printed + "' does not parse: " + e.what(), text);
    }
  } catch (const mot::io::ExpressionError& e) {
    checkColumn(e, text);
  } catch (const std::exception& e) {
    fail(std::string("parseStackExpression threw something other than an ExpressionError: ") + e.what(), text);
  }

  try {
    const mot::io::StackSymbols symbols = makeSymbols();
    mot::stack::Stack stack = mot::io::buildStack(text, symbols);
    mot::stack::AutoStack auto_stack(std::move(stack));
    auto_stack.update();
  } catch (const mot::io::ExpressionError& e) {
    checkColumn(e, text);
  } catch (const std::exception& e) {
    fail(std::string("buildStack or AutoStack threw something other than an ExpressionError: ") + e.what(), text);
  }
  return 0;
}
