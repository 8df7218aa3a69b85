#pragma once
// Smoothness of a closed-loop run, measured on the joint velocities applied cycle after cycle (what a motor
// would feel), per joint:
//
//     max |Δv|, mean |Δv|      Δv_k = v_k − v_{k−1} (rad/s per cycle; the first cycle starts from v = 0)
//     alternations             cycles k where v changed sign on this cycle and on the previous one
//                              (v_k·v_{k−1} < 0 and v_{k−1}·v_{k−2} < 0), both times with a jump
//                              |Δv| > threshold: the two-cycle bang-bang of a chattering stack. A smooth
//                              reversal crosses zero once, and a joint at rest flipping the sign of a
//                              rounding-level velocity jumps by less than the threshold: neither counts
//     sustained alternations   cycles that are the third (or later) alternation in a row of one joint:
//                              v flipping sign on at least four consecutive cycles, the stall of a
//                              stack bang-banging between two bounds (a single blip, + − +, is not)
//     acceleration alternations the same one order up, on Δv (Δv changes sign twice in a row, the three
//                              |Δv| > threshold): bang-bang inside an acceleration box
//
// The threshold (rad/s) ignores rounding-level sign changes of a joint at rest. add() does not allocate.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mot::io {

class SmoothnessMeter {
 public:
  /// Joint coordinates [first, first + count) of v are measured (a floating base's 6 are not joints).
  SmoothnessMeter(int first = 0, int count = 0, double threshold = 1e-4);
  void add(const Eigen::Ref<const Eigen::VectorXd>& v);

  int cycles() const { return cycles_; }
  double threshold() const { return threshold_; }
  const Eigen::VectorXd& maxDv() const { return max_dv_; }
  Eigen::VectorXd meanDv() const;
  const Eigen::VectorXi& alternations() const { return alternations_; }
  const Eigen::VectorXi& accelerationAlternations() const { return acc_alternations_; }
  const Eigen::VectorXi& sustainedAlternations() const { return sustained_; }
  /// First v coordinate measured.
  int first() const { return first_; }

 private:
  int first_, cycles_ = 0;
  double threshold_;
  Eigen::VectorXd v1_, v2_, dv1_, dv2_, max_dv_, sum_dv_;
  Eigen::VectorXi alternations_, acc_alternations_, sustained_, run_;
};

/// One line per run and the worst joints: "max |Δv| ... (joint), mean ..., alternations ...". `names` are the
/// v coordinate names of the model (coordinateNames(model, true)).
std::string summarizeSmoothness(const SmoothnessMeter& meter, const std::vector<std::string>& names);

}  // namespace mot::io
