#include "mot/io/smoothness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace mot::io {

SmoothnessMeter::SmoothnessMeter(int first, int count, double threshold) : first_(first), threshold_(threshold) {
  if (first < 0 || count < 0 || !(threshold >= 0)) throw std::invalid_argument("SmoothnessMeter: bad range or threshold");
  v1_.setZero(count);
  v2_.setZero(count);
  dv1_.setZero(count);
  dv2_.setZero(count);
  max_dv_.setZero(count);
  sum_dv_.setZero(count);
  alternations_.setZero(count);
  acc_alternations_.setZero(count);
  sustained_.setZero(count);
  run_.setZero(count);
}

void SmoothnessMeter::add(const Eigen::Ref<const Eigen::VectorXd>& v) {
  const Eigen::Index n = v1_.size();
  if (v.size() < first_ + n) throw std::invalid_argument("SmoothnessMeter::add: v too short");
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = v[first_ + i], dv = x - v1_[i], adv = std::abs(dv);
    max_dv_[i] = std::max(max_dv_[i], adv);
    sum_dv_[i] += adv;
    const bool jumps = cycles_ >= 2 && adv > threshold_ && std::abs(dv1_[i]) > threshold_;
    if (jumps && x * v1_[i] < 0 && v1_[i] * v2_[i] < 0) {
      ++alternations_[i];
      if (++run_[i] >= 3) ++sustained_[i];
    } else {
      run_[i] = 0;
    }
    if (jumps && std::abs(dv2_[i]) > threshold_ && dv * dv1_[i] < 0 && dv1_[i] * dv2_[i] < 0) ++acc_alternations_[i];
    v2_[i] = v1_[i];
    v1_[i] = x;
    dv2_[i] = dv1_[i];
    dv1_[i] = dv;
  }
  ++cycles_;
}

Eigen::VectorXd SmoothnessMeter::meanDv() const { return cycles_ ? Eigen::VectorXd(sum_dv_ / cycles_) : sum_dv_; }

std::string summarizeSmoothness(const SmoothnessMeter& m, const std::vector<std::string>& names) {
  std::ostringstream out;
  char line[320];
  const Eigen::Index n = m.maxDv().size();
  if (n == 0 || m.cycles() == 0) return "  smoothness  (no joint)\n";
  Eigen::Index worst = 0;
  m.maxDv().maxCoeff(&worst);
  const Eigen::VectorXd mean = m.meanDv();
  auto name = [&](Eigen::Index i) { return names[static_cast<std::size_t>(m.first() + i)].c_str(); };
  std::snprintf(line, sizeof line,
                "  smoothness  max |dv| per cycle %.4g rad/s (%s), mean %.3g; two-cycle sign alternations %d (sustained %d), "
                "of dv %d (|dv| > %g)\n",
                m.maxDv()[worst], name(worst), mean.mean(), m.alternations().sum(), m.sustainedAlternations().sum(),
                m.accelerationAlternations().sum(), m.threshold());
  out << line;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return m.maxDv()[a] > m.maxDv()[b]; });
  out << "    joint            max |dv|    mean |dv|   alternations (v, dv)\n";
  for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()); ++k) {
    const auto i = order[k];
    std::snprintf(line, sizeof line, "    %-16s %-11.4g %-11.4g %d, %d\n", name(i), m.maxDv()[i], mean[i],
                  m.alternations()[i], m.accelerationAlternations()[i]);
    out << line;
  }
  return out.str();
}

}  // namespace mot::io
