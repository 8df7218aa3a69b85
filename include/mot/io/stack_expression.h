#pragma once
// A Math-of-Tasks stack written as text, e.g. in a YAML problem file:
//
//     "((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits"
//
// Grammar (recursive descent; every binary operator is left-associative):
//
//     stack    := priority ( "<<" priority )*          lowest precedence
//     priority := sum ( "/" sum )*
//     sum      := product ( "+" product )*
//     product  := NUMBER "*" product | primary          highest precedence
//     primary  := IDENTIFIER | "(" stack ")"
//     IDENTIFIER := [A-Za-z_][A-Za-z0-9_]*     NUMBER := a decimal floating-point literal (1, 0.5, 1e-3)
//
// Precedence `*` > `+` > `/` > `<<`. This is C++'s order for every expression that compiles in C++ with
// mot/stack/stack.h, except `+` against `/`: C++ puts `/` above `+`, but there an unparenthesised mix of the
// two (`A + B / C`) does not compile (a Task plus a Stack), so ranking `+` above `/` only gives a meaning
// — the paper's — to text that C++ rejects, and never changes the meaning of text C++ accepts.
//
// Meaning (evaluated with the operators of mot/stack/stack.h, so the result is the very Stack the C++
// expression builds):
//     T1 + T2   soft priority (tasks);     C1 + C2   both constraints
//     w * T     T's cost scaled by w (w ≥ 0)
//     A / B     hard priority (tasks, levels or stacks)
//     S << C    C local to S's level when S is a task or a level, global when S is a stack of several levels
//     S << T    the task T as an equality constraint (TaskToConstraint)
// A name is looked up first among the tasks, then the constraints. Errors throw ExpressionError with the
// 1-based column of the offending token and, for an unknown name, the closest defined names.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mot/stack/stack.h"

namespace mot::io {

/// A syntax or type error in a stack expression, at `column()` (1-based, in the expression text).
class ExpressionError : public std::invalid_argument {
 public:
  ExpressionError(int column, const std::string& reason)
      : std::invalid_argument("column " + std::to_string(column) + ": " + reason), column_(column), reason_(reason) {}
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  int column_;
  std::string reason_;
};

/// The parse tree of an expression.
struct ExpressionNode {
  enum class Kind { Name, Scale, Sum, Priority, Constrain };
  Kind kind = Kind::Name;
  std::string name;      ///< Kind::Name
  double factor = 1.0;   ///< Kind::Scale: factor * left
  std::unique_ptr<ExpressionNode> left, right;
  int column = 1;        ///< of the name, or of the operator

  /// Fully parenthesised text, e.g. "((A + B) / C) << D" (tests, diagnostics).
  std::string toString() const;
};

/// Parses `text` (throws ExpressionError on a syntax error).
std::unique_ptr<ExpressionNode> parseStackExpression(std::string_view text);

/// The names an expression may use.
struct StackSymbols {
  std::map<std::string, tasks::Task::Ptr, std::less<>> tasks;
  std::map<std::string, constraints::Constraint::Ptr, std::less<>> constraints;
};

/// Parses and evaluates `text` into a Stack. Throws ExpressionError for a syntax error, an undefined name, or
/// an operator applied to the wrong kinds (a constraint left of `/`, a stack right of `<<`, ...).
stack::Stack buildStack(std::string_view text, const StackSymbols& symbols);

}  // namespace mot::io
