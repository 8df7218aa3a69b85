#include "mot/io/stack_expression.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "mot/common/names.h"

namespace mot::io {

namespace {

struct Token {
  enum class Type { Name, Number, Plus, Slash, Shift, Star, LParen, RParen, End };
  Type type = Type::End;
  std::string text;
  double number = 0;
  int column = 1;
};

const char* describe(Token::Type t) {
  switch (t) {
    case Token::Type::Name: return "a name";
    case Token::Type::Number: return "a number";
    case Token::Type::Plus: return "'+'";
    case Token::Type::Slash: return "'/'";
    case Token::Type::Shift: return "'<<'";
    case Token::Type::Star: return "'*'";
    case Token::Type::LParen: return "'('";
    case Token::Type::RParen: return "')'";
    case Token::Type::End: return "the end of the expression";
  }
  return "?";
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char ch = s[i];
    const int column = static_cast<int>(i) + 1;
    if (std::isspace(static_cast<unsigned char>(ch))) {
      ++i;
      continue;
    }
    Token t;
    t.column = column;
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      t.type = Token::Type::Name;
      t.text = std::string(s.substr(i, j - i));
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
      // strtod on a bounded copy: it accepts exactly the decimal literals we document (and stops at '*').
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                              ((s[j] == '-' || s[j] == '+') && j > i && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
        ++j;
      const std::string literal(s.substr(i, j - i));
      char* end = nullptr;
      t.number = std::strtod(literal.c_str(), &end);
      // strtod also reads hexadecimal ("0x1p3"); the grammar, and toString's output, are decimal.
      if (end != literal.c_str() + literal.size() || literal.find_first_of("xX") != std::string::npos)
        throw ExpressionError(column, "malformed number '" + literal + "'");
      // An overflow gives inf (a weight no task can take, and text toString cannot write back as a number).
      if (!std::isfinite(t.number)) throw ExpressionError(column, "number '" + literal + "' is out of range");
      t.type = Token::Type::Number;
      t.text = literal;
      i = j;
    } else if (ch == '<') {
      if (i + 1 >= s.size() || s[i + 1] != '<') throw ExpressionError(column, "expected '<<', found a single '<'");
      t.type = Token::Type::Shift;
      t.text = "<<";
      i += 2;
    } else {
      switch (ch) {
        case '+': t.type = Token::Type::Plus; break;
        case '/': t.type = Token::Type::Slash; break;
        case '*': t.type = Token::Type::Star; break;
        case '(': t.type = Token::Type::LParen; break;
        case ')': t.type = Token::Type::RParen; break;
        default:
          throw ExpressionError(column, std::string("unexpected character '") + ch +
                                            "' (operators: + / << * and parentheses)");
      }
      t.text = std::string(1, ch);
      ++i;
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.column = static_cast<int>(s.size()) + 1;
  out.push_back(end);
  return out;
}

// Bounds that keep the recursive parser, the evaluation and the tree's destruction well inside any thread's
// stack (a stack expression is a few dozen tokens): deeper or longer input is refused by name.
constexpr int kMaxDepth = 200;
constexpr std::size_t kMaxTokens = 4000;

class Parser {
 public:
  explicit Parser(std::string_view text) : tokens_(tokenize(text)) {
    if (tokens_.size() > kMaxTokens)
      throw ExpressionError(tokens_[kMaxTokens].column, "the stack expression is longer than " +
                                                            std::to_string(kMaxTokens) + " names and operators");
  }

  std::unique_ptr<ExpressionNode> parse() {
    if (peek().type == Token::Type::End) throw ExpressionError(peek().column, "empty stack expression");
    auto node = parseStack();
    if (peek().type != Token::Type::End) {
      const Token& t = peek();
      throw ExpressionError(t.column, std::string("unexpected ") + describe(t.type) +
                                          (t.type == Token::Type::RParen ? " (unbalanced parentheses)"
                                                                          : " (expected an operator)"));
    }
    return node;
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_++]; }

  static std::unique_ptr<ExpressionNode> binary(ExpressionNode::Kind kind, int column,
                                                std::unique_ptr<ExpressionNode> l, std::unique_ptr<ExpressionNode> r) {
    auto n = std::make_unique<ExpressionNode>();
    n->kind = kind;
    n->column = column;
    n->left = std::move(l);
    n->right = std::move(r);
    return n;
  }

  std::unique_ptr<ExpressionNode> parseStack() {
    auto left = parsePriority();
    while (peek().type == Token::Type::Shift) {
      const int column = next().column;
      left = binary(ExpressionNode::Kind::Constrain, column, std::move(left), parsePriority());
    }
    return left;
  }
  std::unique_ptr<ExpressionNode> parsePriority() {
    auto left = parseSum();
    while (peek().type == Token::Type::Slash) {
      const int column = next().column;
      left = binary(ExpressionNode::Kind::Priority, column, std::move(left), parseSum());
    }
    return left;
  }
  std::unique_ptr<ExpressionNode> parseSum() {
    auto left = parseProduct();
    while (peek().type == Token::Type::Plus) {
      const int column = next().column;
      left = binary(ExpressionNode::Kind::Sum, column, std::move(left), parseProduct());
    }
    return left;
  }
  std::unique_ptr<ExpressionNode> parseProduct() {
    if (peek().type == Token::Type::Number) {
      const Token number = next();
      if (peek().type != Token::Type::Star)
        throw ExpressionError(peek().column, std::string("expected '*' after the number '") + number.text +
                                                 "', found " + describe(peek().type));
      next();
      auto n = std::make_unique<ExpressionNode>();
      n->kind = ExpressionNode::Kind::Scale;
      n->factor = number.number;
      n->column = number.column;
      const Nesting nesting(*this, number.column);
      n->left = parseProduct();
      return n;
    }
    return parsePrimary();
  }
  std::unique_ptr<ExpressionNode> parsePrimary() {
    const Token& t = peek();
    if (t.type == Token::Type::Name) {
      auto n = std::make_unique<ExpressionNode>();
      n->kind = ExpressionNode::Kind::Name;
      n->name = t.text;
      n->column = t.column;
      next();
      return n;
    }
    if (t.type == Token::Type::LParen) {
      const int open = next().column;
      if (peek().type == Token::Type::RParen) throw ExpressionError(peek().column, "empty parentheses");
      const Nesting nesting(*this, open);
      auto inner = parseStack();
      if (peek().type != Token::Type::RParen)
        throw ExpressionError(peek().column, std::string("expected ')' to close the '(' at column ") +
                                                 std::to_string(open) + ", found " + describe(peek().type));
      next();
      return inner;
    }
    throw ExpressionError(t.column, std::string("expected a task or constraint name or '(', found ") +
                                        describe(t.type));
  }

  // One level of parentheses or of `w *`, for as long as it is parsed.
  struct Nesting {
    Nesting(Parser& p, int column) : parser(p) {
      if (++parser.depth_ > kMaxDepth)
        throw ExpressionError(column, "parentheses (or weights) nested deeper than " + std::to_string(kMaxDepth) +
                                          " levels");
    }
    ~Nesting() { --parser.depth_; }
    Parser& parser;
  };

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

// What a sub-expression evaluates to: the four kinds of operand of mot/stack/stack.h.
struct Value {
  enum class Kind { Task, Level, Stack, Constraint };
  Kind kind = Kind::Task;
  tasks::Task::Ptr task;
  stack::Level level;
  stack::Stack stack;
  constraints::Constraint::Ptr constraint;
};

const char* kindName(Value::Kind k) {
  switch (k) {
    case Value::Kind::Task: return "a task";
    case Value::Kind::Level: return "a level (a task with local constraints)";
    case Value::Kind::Stack: return "a stack";
    case Value::Kind::Constraint: return "a constraint";
  }
  return "?";
}

stack::Stack asStack(Value&& v) {
  switch (v.kind) {
    case Value::Kind::Task: return stack::toStack(v.task);
    case Value::Kind::Level: return stack::toStack(v.level);
    case Value::Kind::Stack: return std::move(v.stack);
    case Value::Kind::Constraint: break;
  }
  return {};
}

class Evaluator {
 public:
  explicit Evaluator(const StackSymbols& symbols) : symbols_(symbols) {}

  // A sum that is not all tasks (constraints, or a mistake): its terms' values (`values`, in order, from
  // `next`) summed pairwise along the '+' nodes as written, so that an error names the '+' where the kinds
  // first differ. The terms were evaluated once, by the caller.
  Value foldSum(const ExpressionNode& n, std::vector<Value>& values, std::size_t& next) {
    if (n.kind != ExpressionNode::Kind::Sum) return std::move(values[next++]);
    Value l = foldSum(*n.left, values, next);
    Value r = foldSum(*n.right, values, next);
    return sumOf(n, std::move(l), std::move(r));
  }

  Value sumOf(const ExpressionNode& n, Value l, Value r) {
    Value out;
    if (l.kind == Value::Kind::Task && r.kind == Value::Kind::Task) {
      out.task = tasks::aggregate(std::move(l.task), std::move(r.task));
      return out;
    }
    if (l.kind == Value::Kind::Constraint && r.kind == Value::Kind::Constraint) {
      out.kind = Value::Kind::Constraint;
      out.constraint = constraints::aggregate(std::move(l.constraint), std::move(r.constraint));
      return out;
    }
    throw ExpressionError(n.column, std::string("'+' sums two tasks or two constraints, not ") + kindName(l.kind) +
                                        " and " + kindName(r.kind) +
                                        (l.kind == Value::Kind::Stack || r.kind == Value::Kind::Stack
                                             ? " (parenthesise the sum: (A + B) / C)"
                                             : ""));
  }

  Value eval(const ExpressionNode& n) {
    switch (n.kind) {
      case ExpressionNode::Kind::Name: return lookup(n);
      case ExpressionNode::Kind::Scale: {
        Value inner = eval(*n.left);
        if (inner.kind != Value::Kind::Task)
          throw ExpressionError(n.column, std::string("'*' scales a task, not ") + kindName(inner.kind));
        if (!(n.factor >= 0)) throw ExpressionError(n.column, "a task's weight must be >= 0");
        Value out;
        out.task = tasks::scale(n.factor, inner.task);
        return out;
      }
      case ExpressionNode::Kind::Sum: {
        // A sum of tasks is built once from all its terms (linear in its size; folding '+' pairwise sized
        // n − 1 growing Aggregated). Its terms: the leaves of the '+' nodes below, in order.
        std::vector<const ExpressionNode*> terms, todo{&n};
        while (!todo.empty()) {
          const ExpressionNode* at = todo.back();
          todo.pop_back();
          if (at->kind == ExpressionNode::Kind::Sum) {
            todo.push_back(at->right.get());
            todo.push_back(at->left.get());
          } else {
            terms.push_back(at);
          }
        }
        std::vector<Value> values;
        values.reserve(terms.size());
        bool all_tasks = true;
        for (const ExpressionNode* t : terms) {
          values.push_back(eval(*t));
          all_tasks = all_tasks && values.back().kind == Value::Kind::Task;
        }
        if (all_tasks) {
          std::vector<tasks::Task::Ptr> operands;
          operands.reserve(values.size());
          // Moved, so that a temporary sum is spliced exactly as `a + b + c` does in C++.
          for (auto& v : values) operands.push_back(std::move(v.task));
          Value out;
          out.task = tasks::aggregate(std::move(operands));
          return out;
        }
        std::size_t next = 0;
        return foldSum(n, values, next);
      }
      case ExpressionNode::Kind::Priority: {
        Value l = eval(*n.left), r = eval(*n.right);
        for (const Value* v : {&l, &r})
          if (v->kind == Value::Kind::Constraint)
            throw ExpressionError(n.column, "'/' orders tasks, levels or stacks; a constraint goes right of '<<'");
        Value out;
        out.kind = Value::Kind::Stack;
        out.stack = asStack(std::move(l));
        out.stack.append(asStack(std::move(r)));
        return out;
      }
      case ExpressionNode::Kind::Constrain: {
        Value l = eval(*n.left), r = eval(*n.right);
        if (l.kind == Value::Kind::Constraint)
          throw ExpressionError(n.column, "the left of '<<' must be a task, a level or a stack, not a constraint");
        if (r.kind != Value::Kind::Constraint && r.kind != Value::Kind::Task)
          throw ExpressionError(n.column, std::string("the right of '<<' must be a constraint or a task, not ") +
                                              kindName(r.kind));
        const constraints::Constraint::Ptr c =
            r.kind == Value::Kind::Constraint ? stack::toConstraint(r.constraint) : stack::toConstraint(r.task);
        Value out;
        switch (l.kind) {
          case Value::Kind::Task:
            out.kind = Value::Kind::Level;
            out.level = stack::operator<<(l.task, c);
            break;
          case Value::Kind::Level:
            out.kind = Value::Kind::Level;
            out.level = stack::operator<<(l.level, c);
            break;
          default:
            out.kind = Value::Kind::Stack;
            out.stack = stack::operator<<(l.stack, c);
            break;
        }
        return out;
      }
    }
    throw ExpressionError(n.column, "internal error: unknown node");
  }

 private:
  Value lookup(const ExpressionNode& n) const {
    Value v;
    if (const auto it = symbols_.tasks.find(n.name); it != symbols_.tasks.end()) {
      v.task = it->second;
      return v;
    }
    if (const auto it = symbols_.constraints.find(n.name); it != symbols_.constraints.end()) {
      v.kind = Value::Kind::Constraint;
      v.constraint = it->second;
      return v;
    }
    std::vector<std::string> names;
    for (const auto& [name, task] : symbols_.tasks) names.push_back(name);
    for (const auto& [name, constraint] : symbols_.constraints) names.push_back(name);
    try {
      findNameOrThrow(n.name, names, "task or constraint");
    } catch (const std::invalid_argument& e) {
      throw ExpressionError(n.column, e.what());
    }
    throw ExpressionError(n.column, "unknown name '" + n.name + "'");
  }

  const StackSymbols& symbols_;
};

}  // namespace

std::string ExpressionNode::toString() const {
  switch (kind) {
    case Kind::Name: return name;
    case Kind::Scale: {
      char buffer[32];
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, factor);
      return std::string(buffer, r.ptr) + " * " + left->toString();
    }
    case Kind::Sum: return "(" + left->toString() + " + " + right->toString() + ")";
    case Kind::Priority: return "(" + left->toString() + " / " + right->toString() + ")";
    case Kind::Constrain: return "(" + left->toString() + " << " + right->toString() + ")";
  }
  return "?";
}

std::unique_ptr<ExpressionNode> parseStackExpression(std::string_view text) { return Parser(text).parse(); }

stack::Stack buildStack(std::string_view text, const StackSymbols& symbols) {
  const auto tree = parseStackExpression(text);
  Evaluator evaluator(symbols);
  Value v = evaluator.eval(*tree);
  if (v.kind == Value::Kind::Constraint)
    throw ExpressionError(1, "a stack needs at least one task; this expression is only a constraint");
  return asStack(std::move(v));
}

}  // namespace mot::io
