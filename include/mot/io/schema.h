#pragma once
// The problem-file types as the loader reads them: every task and constraint type a file may name, per
// family, with the header that holds its math, one line of what it is, and its own keys, each documented
// (units, default in parentheses, `required:`). There is one list: each type is one entry in its family's
// table in src/io/task_factory.cpp, and that entry is at once the loader's dispatch, its key check, this
// reference, `mot schema`, Python's mot.io.problemTypes() and docs/problem_file_types.md (a test keeps that
// file equal to schemaMarkdown()).
//
//     for (const auto& t : mot::io::problemTypes())
//       if (t.family == "acceleration" && t.kind == "task") std::cout << t.name << ": " << t.summary << "\n";
#include <string>
#include <string_view>
#include <vector>

namespace mot::io {

/// One key of a type: its name in a file and what it takes.
struct KeyDoc {
  std::string name;
  std::string doc;
};

struct TypeDoc {
  std::string family;  ///< "velocity" (x = v), "force" (x = the wrenches) or "acceleration" (x = [q̈ ; wrenches])
  std::string kind;    ///< "task" or "constraint"
  std::string name;    ///< as a file's `type:` names it
  std::string header;  ///< e.g. "mot/tasks/acceleration/com.h"
  std::string summary;
  std::vector<KeyDoc> keys;  ///< its own keys, besides commonKeys(kind)
};

/// Every registered type, velocity tasks first, then velocity constraints, force, acceleration.
std::vector<TypeDoc> problemTypes();
/// The keys every task ("task") or constraint ("constraint") accepts. Throws std::invalid_argument otherwise.
const std::vector<KeyDoc>& commonKeys(std::string_view kind);
/// The keys of the problem file's "sim" and "world" sections (mot sim), documented; what the loader accepts.
/// Throws std::invalid_argument for another section.
const std::vector<KeyDoc>& sectionKeys(std::string_view section);
/// The types' reference as Markdown (docs/problem_file_types.md is this text; `mot schema` prints it).
std::string schemaMarkdown();

}  // namespace mot::io
