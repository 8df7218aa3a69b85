// libFuzzer harness of the YAML problem loader, mot::io::loadProblem (mot/io/problem_file.h).
//
// Input: the bytes of a problem file. They are written to a file in a directory laid out like the source
// tree (<dir>/mot/examples/input.yaml beside <dir>/shared -> the robot models), so the relative model paths
// of examples/*.yaml (the seeds) resolve.
// Speed: a model file is loaded (MuJoCo compile, ~0.1 s under ASan) once per (path, options); each input
// gets a clone of it (LoadOverrides::load_model, ModelInterface::clone). A load that fails is remembered
// as its message, so the loader sees the same std::invalid_argument again. MuJoCo's big blocks (an mjData's
// arena is 11 MB for COMAN, zeroed by mj_makeData) are kept for reuse instead of freed: under ASan every
// large malloc is a fresh mmap, and its page faults were 60% of the time. ASan still sees each block's
// bounds (they come from malloc); it no longer sees a use after free inside one, nor does it anyway see
// MuJoCo's own (uninstrumented) accesses.
// Asserts: loadProblem either returns or throws mot::io::FileError naming this file; any other exception, a
// crash, or an ASan/UBSan report is a finding. A problem that loads is also updated once
// (LoadedProblem::update), which is what every user does next.
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <variant>

#include "mot/io/problem_file.h"

namespace {

// ---- MuJoCo's allocations: blocks of 1 MB and more are pooled by size ----
constexpr std::size_t kPooled = std::size_t{1} << 20;
struct Pool {
  std::unordered_map<void*, std::size_t> sizes;       // every live or pooled big block
  std::unordered_multimap<std::size_t, void*> free;   // pooled, by size
};
// Never destroyed: the cached models free their blocks into it at exit, and LeakSanitizer, which runs after
// the static destructors, finds the pooled blocks through this pointer.
Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

void* mujocoMalloc(std::size_t size) {
  if (size >= kPooled) {
    if (auto it = pool().free.find(size); it != pool().free.end()) {
      void* p = it->second;
      pool().free.erase(it);
      return p;
    }
  }
  void* p = std::aligned_alloc(64, (size + 63) / 64 * 64);  // MuJoCo wants 8-byte alignment at least
  if (p && size >= kPooled) pool().sizes[p] = size;
  return p;
}

void mujocoFree(void* p) {
  if (const auto it = pool().sizes.find(p); it != pool().sizes.end()) {
    pool().free.emplace(it->second, p);
    return;
  }
  std::free(p);
}

const std::string& inputPath() {
  // One file per process (the pid), so parallel fuzzing jobs do not overwrite each other's input.
  static const std::string path = std::string(MOT_FUZZ_YAML_DIR) + "/input_" + std::to_string(getpid()) + ".yaml";
  return path;
}

// The model of (path, options): a clone of the first load, or that load's error again.
std::shared_ptr<mot::model::ModelInterface> cachedModel(const std::string& path, const mot::model::LoadOptions& options) {
  using Entry = std::variant<std::shared_ptr<mot::model::ModelInterface>, std::string>;
  static std::map<std::string, Entry> cache;
  const std::string key = path + '\n' + options.srdf_path + '\n' + (options.floating_base ? "1" : "0");
  auto it = cache.find(key);
  if (it == cache.end()) {
    if (cache.size() >= 64) cache.clear();  // the fuzzer can spell many paths; keep memory bounded
    Entry entry;
    try {
      entry = mot::model::loadModel(path, options);
    } catch (const std::invalid_argument& e) {
      entry = std::string(e.what());
    }
    it = cache.emplace(key, std::move(entry)).first;
  }
  if (const auto* error = std::get_if<std::string>(&it->second)) throw std::invalid_argument(*error);
  return std::get<0>(it->second)->clone();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mju_user_malloc = mujocoMalloc;  // before MuJoCo allocates anything
  mju_user_free = mujocoFree;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = inputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    mot::io::LoadOverrides overrides;
    overrides.load_model = cachedModel;
    mot::io::LoadedProblem p = mot::io::loadProblem(path, overrides);
    p.update();
  } catch (const mot::io::FileError& e) {
    if (e.file() != path) {
      std::fprintf(stderr, "FileError names '%s', not the loaded file: %s\n", e.file().c_str(), e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loadProblem threw something other than a FileError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
