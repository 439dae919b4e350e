// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/doa_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "doaslam/dataset/association.hpp"
#include "doaslam/error.hpp"
#include "doaslam/eval/assignment.hpp"
#include "doaslam/eval/error_statistics.hpp"

namespace doaslam::eval {

namespace {

// gated matches cost this much more than any sum of real errors, so the assignment first
// maximises the number of matches within the gate, then minimises their total error
constexpr double kGatedCost = 1e6;

template <typename T>
std::vector<std::pair<double, std::vector<const T*>>> GroupByTime(const std::vector<T>& items) {
  std::vector<std::pair<double, std::vector<const T*>>> frames;
  for (const auto& item : items) {
    if (frames.empty() || frames.back().first != item.t_s) frames.push_back({item.t_s, {}});
    frames.back().second.push_back(&item);
  }
  return frames;
}

double Ospa(const std::vector<double>& truth_deg, const std::vector<double>& est_deg, double c, double p) {
  const std::size_t n = truth_deg.size(), m = est_deg.size();
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          std::pow(std::min(c, AzimuthDistanceDeg(truth_deg[i], est_deg[j])), p);
    }
  }
  double sum = 0.0;
  const auto assignment = MinCostAssignment(cost);
  for (std::size_t i = 0; i < n; ++i) {
    if (assignment[i] >= 0) sum += cost(static_cast<Eigen::Index>(i), assignment[i]);
  }
  const double k = static_cast<double>(std::max(n, m));
  const double unmatched = static_cast<double>(std::max(n, m) - std::min(n, m));
  return std::pow((std::pow(c, p) * unmatched + sum) / k, 1.0 / p);
}

}  // namespace

void DoaMetricsOptions::Validate() const {
  DOASLAM_CHECK_OPTION("DoaMetricsOptions", gate_deg, gate_deg > 0 && gate_deg <= 180);
  DOASLAM_CHECK_OPTION("DoaMetricsOptions", ospa_cutoff_deg, ospa_cutoff_deg > 0 && ospa_cutoff_deg <= 180);
  DOASLAM_CHECK_OPTION("DoaMetricsOptions", max_frame_diff_s, std::isfinite(max_frame_diff_s) && max_frame_diff_s > 0);
}

double AzimuthDistanceDeg(double a_deg, double b_deg) {
  double d = std::fmod(a_deg - b_deg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return std::abs(d);
}

DoaMetrics ComputeDoaMetrics(const std::vector<dataset::DoaLabel>& groundtruth,
                             const std::vector<dataset::DoaEstimate>& estimates,
                             const DoaMetricsOptions& options) {
  options.Validate();
  if (groundtruth.empty()) throw InputError("DOA ground truth has no active source in any frame");
  const auto gt_frames = GroupByTime(groundtruth);
  const auto est_frames = GroupByTime(estimates);

  // pair frames one-to-one by time (the TUM rule), so a missing frame on either side is explicit
  std::vector<double> t_gt, t_est;
  for (const auto& f : gt_frames) t_gt.push_back(f.first);
  for (const auto& f : est_frames) t_est.push_back(f.first);
  const auto pairs = dataset::AssociateTimestamps(t_gt, t_est, {.max_difference_s = options.max_frame_diff_s});
  const double first_t = std::min(t_gt.front(), t_est.empty() ? t_gt.front() : t_est.front());
  const double last_t = std::max(t_gt.back(), t_est.empty() ? t_gt.back() : t_est.back());
  // frames are 8 ms apart at 125 Hz: the smaller of the median steps between ground-truth frames
  // and between estimate frames; frames without an active source or without a peak leave gaps
  // in one list or the other, which would stretch a step taken from it alone. One interval of
  // slack either side counts as overlapping.
  double frame_dt_s = std::numeric_limits<double>::infinity();
  for (const std::vector<double>* t : {&t_gt, &t_est}) {
    if (t->size() >= 2) frame_dt_s = std::min(frame_dt_s, MedianStep_s(*t));
  }
  if (!std::isfinite(frame_dt_s)) frame_dt_s = 0.008;
  if (!t_est.empty() &&
      (t_est.back() < t_gt.front() - frame_dt_s || t_est.front() > t_gt.back() + frame_dt_s)) {
    throw InputError("DOA estimates and ground truth do not overlap in time (estimates " +
                     std::to_string(t_est.front()) + "–" + std::to_string(t_est.back()) +
                     " s, ground truth " + std::to_string(t_gt.front()) + "–" +
                     std::to_string(t_gt.back()) + " s)");
  }

  std::vector<int> est_of_gt(gt_frames.size(), -1);
  std::vector<bool> est_used(est_frames.size(), false);
  for (const auto& p : pairs) {
    est_of_gt[p.first] = static_cast<int>(p.second);
    est_used[p.second] = true;
  }

  DoaMetrics m{.gate_deg = options.gate_deg};
  std::map<int, std::size_t> active, detected;
  double error_sum = 0.0, ospa1_sum = 0.0, ospa2_sum = 0.0;
  auto add_frame = [&](const std::vector<const dataset::DoaLabel*>& truths,
                       const std::vector<const dataset::DoaEstimate*>& ests) {
    std::vector<double> truth_deg, est_deg;
    for (const auto* t : truths) truth_deg.push_back(t->azimuth_deg);
    for (const auto* e : ests) est_deg.push_back(e->azimuth_deg);
    Eigen::MatrixXd cost(static_cast<Eigen::Index>(truths.size()), static_cast<Eigen::Index>(ests.size()));
    for (std::size_t i = 0; i < truths.size(); ++i) {
      for (std::size_t j = 0; j < ests.size(); ++j) {
        const double d = AzimuthDistanceDeg(truth_deg[i], est_deg[j]);
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = d <= options.gate_deg ? d : kGatedCost;
      }
    }
    const auto assignment = MinCostAssignment(cost);
    for (std::size_t i = 0; i < truths.size(); ++i) {
      ++active[truths[i]->source_id];
      const int j = assignment[i];
      DoaTruthMatch& match = m.truth_matches.emplace_back(DoaTruthMatch{.truth = *truths[i]});
      if (j >= 0 && cost(static_cast<Eigen::Index>(i), j) < kGatedCost) {
        ++m.matched;
        ++detected[truths[i]->source_id];
        error_sum += cost(static_cast<Eigen::Index>(i), j);
        match.estimate_deg = est_deg[static_cast<std::size_t>(j)];
      }
    }
    m.truths += truths.size();
    m.estimates += ests.size();
    ++m.frames;
    ospa1_sum += Ospa(truth_deg, est_deg, options.ospa_cutoff_deg, 1.0);
    ospa2_sum += Ospa(truth_deg, est_deg, options.ospa_cutoff_deg, 2.0);
  };

  // frames inside the ground-truth span: estimate frames with no active source are false alarms
  for (std::size_t g = 0; g < gt_frames.size(); ++g) {
    const int e = est_of_gt[g];
    add_frame(gt_frames[g].second, e >= 0 ? est_frames[static_cast<std::size_t>(e)].second
                                          : std::vector<const dataset::DoaEstimate*>{});
  }
  for (std::size_t e = 0; e < est_frames.size(); ++e) {
    if (!est_used[e]) add_frame({}, est_frames[e].second);
  }

  const double truths = static_cast<double>(m.truths);
  const double false_alarms = static_cast<double>(m.estimates - m.matched);
  // the span covered plus one frame interval
  m.duration_s = last_t - first_t + frame_dt_s;
  m.mae_deg = m.matched ? error_sum / static_cast<double>(m.matched) : 0.0;
  m.miss_rate = 1.0 - static_cast<double>(m.matched) / truths;
  m.false_alarm_rate = false_alarms / truths;
  m.false_alarms_per_s = false_alarms / m.duration_s;
  m.precision = m.estimates ? static_cast<double>(m.matched) / static_cast<double>(m.estimates) : 0.0;
  m.ospa1_deg = ospa1_sum / static_cast<double>(m.frames);
  m.ospa2_deg = ospa2_sum / static_cast<double>(m.frames);
  for (const auto& [id, n] : active) {
    m.detection_probability[id] = static_cast<double>(detected[id]) / static_cast<double>(n);
  }
  return m;
}

}  // namespace doaslam::eval
