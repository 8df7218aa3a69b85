// Curves of size: how loading a problem grows with what it holds.
//  - BM_StackSum/n: a problem file whose stack is one sum of n Cartesian tasks on COMAN (its load, the sum
//    built once: linear in n; folding '+' pairwise was cubic: 0.5, 1.6, 10.2 s at 100, 200, 400).
//  - BM_ColumnNames/j: the log's coordinate names of a robot of j joints (a star of links on one root;
//    linear in j; the search of each joint's next coordinate was cubic: 110 s of a 2,000-joint run).
//  - BM_ChainLoad/n: a URDF serial chain of n links (MuJoCo's XML reader stopped near 500 nested bodies;
//    the generated MJCF now continues in included files). MuJoCo's compiler itself grows faster than
//    linearly with the depth of a chain, and refuses more than 1023 bodies in series.
//  - BM_UnusedTasksFile/mb: a problem file of about `mb` MB of tasks the stack does not use; peak_rss_MB is
//    the process's peak resident memory after it (a running maximum: the sizes run in increasing order).
// Read the ratios of successive sizes: 2x the size should cost about 2x the time.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <fstream>
#include <string>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/model/model_interface.h"

namespace {

const char* kLinks[] = {"l_sole", "r_sole", "l_wrist", "r_wrist", "Waist", "LElb", "RElb", "LThighUpLeg"};

std::string stackSumFile(int n) {
  std::string text = "model:\n  urdf: " + mot::testing::modelPath("coman/coman.urdf") + "\ntasks:\n";
  std::string stack;
  for (int i = 0; i < n; ++i) {
    text += "  T" + std::to_string(i) + ": {type: Cartesian, link: " + kLinks[i % 8] + "}\n";
    stack += (i ? " + T" : "T") + std::to_string(i);
  }
  text += "stack: \"" + stack + "\"\n";
  return mot::testing::writeTempFile("stack_sum_" + std::to_string(n) + ".yaml", text);
}

void BM_StackSum(benchmark::State& state) {
  const std::string path = stackSumFile(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mot::io::loadProblem(path));
}
BENCHMARK(BM_StackSum)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(2);

std::string starUrdf(int joints) {
  std::string text = "<robot name=\"star\">\n<link name=\"root\"/>\n";
  for (int i = 0; i < joints; ++i) {
    const std::string k = std::to_string(i);
    text += "<link name=\"l" + k + "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" "
            "iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n<joint name=\"j" + k +
            "\" type=\"revolute\"><parent link=\"root\"/><child link=\"l" + k +
            "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return mot::testing::writeTempFile("star_" + std::to_string(joints) + ".urdf", text + "</robot>\n");
}

void BM_ColumnNames(benchmark::State& state) {
  const auto model = mot::model::loadModel(starUrdf(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    benchmark::DoNotOptimize(mot::io::coordinateNames(*model, false));
    benchmark::DoNotOptimize(mot::io::coordinateNames(*model, true));
  }
}
BENCHMARK(BM_ColumnNames)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

std::string chainUrdf(int links) {
  std::string text = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= links; ++i) {
    const std::string k = std::to_string(i), parent = std::to_string(i - 1);
    text += "<link name=\"l" + k + "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" "
            "iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n<joint name=\"j" + k +
            "\" type=\"revolute\"><parent link=\"l" + parent + "\"/><child link=\"l" + k +
            "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
            "velocity=\"1\"/></joint>\n";
  }
  return mot::testing::writeTempFile("chain_" + std::to_string(links) + ".urdf", text + "</robot>\n");
}

void BM_ChainLoad(benchmark::State& state) {
  const std::string path = chainUrdf(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mot::model::loadModel(path));
}
BENCHMARK(BM_ChainLoad)->Arg(125)->Arg(250)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

std::string unusedTasksFile(int megabytes) {
  const std::string path = mot::testing::writeTempFile("unused_" + std::to_string(megabytes) + "mb.yaml", "");
  std::ofstream out(path);
  out << "model:\n  urdf: " << mot::testing::modelPath("coman/coman.urdf") << "\ntasks:\n  Posture: {type: Postural}\n";
  const std::size_t target = static_cast<std::size_t>(megabytes) << 20;
  std::size_t written = 0;
  for (int i = 0; written < target; ++i) {
    const std::string line = "  Unused" + std::to_string(i) + ": {type: Cartesian, link: l_sole, lambda: 1.5, indices: [0, 1, 2]}\n";
    out << line;
    written += line.size();
  }
  out << "stack: \"Posture\"\n";
  return path;
}

void BM_UnusedTasksFile(benchmark::State& state) {
  const std::string path = unusedTasksFile(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mot::io::loadProblem(path));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}
BENCHMARK(BM_UnusedTasksFile)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
