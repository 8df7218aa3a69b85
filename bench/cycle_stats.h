#pragma once
// Per-cycle statistics for the control-cycle benchmarks. Google Benchmark's own figure is the mean over a
// repetition; a controller cares about the typical cycle and the bad ones, so each cycle is also timed
// alone: median_us, p90_us, p99_us and max_us are over the repetition's cycles (the clock reads add about
// 0.05 µs), mean_us is the same set's mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace mot::bench {

inline void reportCycles(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  auto at = [&](double f) { return us[static_cast<std::size_t>(f * static_cast<double>(us.size() - 1))]; };
  double sum = 0;
  for (double t : us) sum += t;
  state.counters["median_us"] = at(0.5);
  state.counters["p90_us"] = at(0.9);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = us.back();
  state.counters["mean_us"] = sum / static_cast<double>(us.size());
}

}  // namespace mot::bench
