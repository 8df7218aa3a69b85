#pragma once
// The founding paper's squat stack on COMAN (floating base): examples/squat_paper.h, the one copy, which
// examples/squat_paper.cpp runs. Shared by the scenario tests, the allocation test and the benchmarks.
#include "squat_paper.h"

namespace mot::testing {

/// Built with the models of MOT_MODELS_DIR by default.
struct SquatProblem : mot::examples::PaperSquat {
  explicit SquatProblem(const std::string& models_dir = MOT_MODELS_DIR) : PaperSquat(models_dir) {}
};

}  // namespace mot::testing
