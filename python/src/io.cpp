// mot.io: the problem files' registered task and constraint types (mot/io/schema.h), read from the loader's
// own tables: the same list the YAML loader dispatches on and docs/problem_file_types.md prints.
#include "common.h"
#include "mot/io/schema.h"

namespace mot::python {

namespace {

py::list keyList(const std::vector<io::KeyDoc>& keys) {
  py::list out;
  for (const auto& k : keys) out.append(py::make_tuple(k.name, k.doc));
  return out;
}

}  // namespace

void bindIo(py::module_& m) {
  auto io = m.def_submodule("io", "Problem files: the registered task and constraint types (mot/io/schema.h).");
  io.def(
      "problemTypes",
      [] {
        py::list out;
        for (const auto& t : io::problemTypes()) {
          py::dict d;
          d["family"] = t.family;
          d["kind"] = t.kind;
          d["name"] = t.name;
          d["header"] = t.header;
          d["summary"] = t.summary;
          d["keys"] = keyList(t.keys);
          out.append(d);
        }
        return out;
      },
      "Every type a problem file may name: dicts with family (velocity | force | acceleration), kind (task | "
      "constraint), name, header, summary and keys, a list of (name, documentation).");
  io.def("commonKeys", [](const std::string& kind) { return keyList(io::commonKeys(kind)); }, py::arg("kind"),
         "The keys every task ('task') or constraint ('constraint') accepts, as (name, documentation).");
  io.def("schemaMarkdown", &io::schemaMarkdown, "The types' reference as Markdown (docs/problem_file_types.md).");
}

}  // namespace mot::python
