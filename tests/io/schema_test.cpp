// The registered problem-file types (mot/io/schema.h) are the loader's own: docs/problem_file_types.md is
// their Markdown to the byte, every header named exists, every key is documented once, and the loader
// accepts exactly the keys the registry lists (a documented key passes the key check, an undocumented one is
// refused with the documented ones suggested).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io_test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/schema.h"

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Schema, TheDocumentIsTheRegistry) {
  const std::string doc = readFile(std::string(MOT_SOURCE_DIR) + "/docs/problem_file_types.md");
  EXPECT_EQ(doc, mot::io::schemaMarkdown())
      << "docs/problem_file_types.md is out of date: build/release/apps/mot schema > docs/problem_file_types.md";
}

TEST(Schema, EveryTypeHasItsHeaderASummaryAndDocumentedKeys) {
  const auto types = mot::io::problemTypes();
  EXPECT_GE(types.size(), 40u);
  std::set<std::string> seen;
  for (const auto& t : types) {
    const std::string id = t.family + " " + t.kind + " " + t.name;
    EXPECT_TRUE(seen.insert(id).second) << id << " is registered twice";
    EXPECT_TRUE(std::filesystem::exists(std::string(MOT_SOURCE_DIR) + "/include/" + t.header)) << id << ": " << t.header;
    EXPECT_FALSE(t.summary.empty()) << id;
    std::set<std::string> keys;
    for (const auto& k : t.keys) {
      EXPECT_TRUE(keys.insert(k.name).second) << id << ": key " << k.name << " twice";
      EXPECT_FALSE(k.doc.empty()) << id << ": key " << k.name;
    }
    for (const auto& k : mot::io::commonKeys(t.kind)) EXPECT_EQ(keys.count(k.name), 0u) << id << " redefines " << k.name;
  }
  for (const char* family : {"velocity", "force", "acceleration"})
    for (const char* kind : {"task", "constraint"}) {
      bool any = false;
      for (const auto& t : types) any = any || (t.family == family && t.kind == kind);
      EXPECT_TRUE(any) << family << " " << kind;
    }
  EXPECT_THROW(mot::io::commonKeys("tasks"), std::invalid_argument);
}

// The loader's key check reads the registry: each type's documented keys pass it (the file may
// then fail on a value, never on "unknown key"), and a key not documented is refused naming the type.
TEST(Schema, TheLoaderAcceptsTheDocumentedKeysAndNoOthers) {
  for (const auto& t : mot::io::problemTypes()) {
    const std::string header = t.family == "velocity" ? ""
                               : t.family == "force" ? "contacts: {links: [l_sole]}\n"
                                                     : "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\n";
    // A file with the type X, given `keys` (a CoM task beside a constraint, for the stack to have a task).
    auto fileWith = [&](const std::string& suffix, const std::string& keys) {
      const std::string x = "{X: {type: " + t.name + keys + "}}";
      const std::string body = t.kind == "task" ? "tasks: " + x + "\nstack: X\n"
                                                : "tasks: {T: {type: CoM}}\nconstraints: " + x + "\nstack: T << X\n";
      return mot::io::testing::writeYaml("schema_" + suffix + t.kind + "_" + t.name + ".yaml",
                                         "model: {urdf: @COMAN@}\n" + header + body);
    };
    std::string keys;
    for (const auto& k : t.keys) keys += ", " + k.name + ": 1";
    try {
      mot::io::loadProblem(fileWith("", keys));
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos) << t.name << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find("missing required key 'tasks'"), std::string::npos) << e.what();
    }
    try {
      mot::io::loadProblem(fileWith("bad_", ", no_such_key: 1"));
      ADD_FAILURE() << t.name << " accepted an undocumented key";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("unknown key 'no_such_key'"), std::string::npos) << t.name << ": " << e.what();
    }
  }
}

}  // namespace
