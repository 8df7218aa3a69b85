#include "mot/io/schema.h"

#include <sstream>

namespace mot::io {

namespace {

void keyList(std::ostringstream& out, const std::vector<KeyDoc>& keys) {
  for (const auto& k : keys) out << "- `" << k.name << "`: " << k.doc << "\n";
}

const char* familyTitle(const std::string& family) {
  if (family == "velocity") return "Velocity (x = v; `variables: velocity`, no contacts section)";
  if (family == "force") return "Force (x = the contact wrenches; `variables: forces`)";
  return "Acceleration (x = [qddot ; wrench:<link> ...]; `variables: inverse_dynamics`)";
}

}  // namespace

std::string schemaMarkdown() {
  std::ostringstream out;
  out << "# Problem-file types\n\n"
         "Every task and constraint type a problem file may name, with its own keys (units, default in parentheses).\n"
         "Generated from the loader's own tables by `mot schema` (mot/io/schema.h): do not edit, a test compares\n"
         "this file with them. The file's other sections are in include/mot/io/problem_file.h.\n\n"
         "Keys of every task:\n\n";
  keyList(out, commonKeys("task"));
  out << "\nKeys of every constraint:\n\n";
  keyList(out, commonKeys("constraint"));
  std::string family, kind;
  for (const auto& t : problemTypes()) {
    if (t.family != family) {
      family = t.family;
      kind.clear();
      out << "\n## " << familyTitle(family) << "\n";
    }
    if (t.kind != kind) {
      kind = t.kind;
      out << "\n### " << (kind == "task" ? "Tasks" : "Constraints") << "\n";
    }
    out << "\n**" << t.name << "**: " << t.summary << " (`" << t.header << "`)\n";
    if (!t.keys.empty()) {
      out << "\n";
      keyList(out, t.keys);
    }
  }
  out << "\n## The sim section (mot sim: mot/sim/simulator.h)\n\n";
  keyList(out, sectionKeys("sim"));
  out << "\n## The world section (mot sim)\n\n";
  keyList(out, sectionKeys("world"));
  return out.str();
}

}  // namespace mot::io
