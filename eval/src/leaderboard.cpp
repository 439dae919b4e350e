// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/leaderboard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace doaslam::eval {

namespace {

std::string Num(double value, const char* format = "%.6g") {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

template <typename T, typename F>
std::string Opt(const std::optional<T>& value, F&& get, const char* format = "%.6g") {
  return value ? Num(get(*value), format) : std::string();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const MethodResult* Find(const std::vector<MethodResult>& results, const std::string& sequence,
                         const std::string& method) {
  for (const auto& r : results) {
    if (r.sequence == sequence && r.method == method) return &r;
  }
  return nullptr;
}

std::vector<std::string> Sequences(const std::vector<MethodResult>& results) {
  std::vector<std::string> names;
  for (const auto& r : results) {
    if (std::find(names.begin(), names.end(), r.sequence) == names.end()) names.push_back(r.sequence);
  }
  return names;
}

std::string Header(const std::string& first, const std::vector<std::string>& columns) {
  std::string h = "| " + first + " |", rule = "|---|";
  for (const auto& c : columns) {
    h += " " + c + " |";
    rule += "---:|";
  }
  return h + "\n" + rule + "\n";
}

// Median and range of each method's ATE over the seeds of each scenario simulated with more than
// one: a single noise realisation can move a method's ATE several-fold (a tracking jump or not).
std::string SeedTable(const std::vector<MethodResult>& results, const std::vector<std::string>& methods,
                      const std::vector<std::string>& sequences) {
  std::vector<std::pair<std::string, std::vector<std::string>>> scenarios;  // in order of appearance
  for (const auto& seq : sequences) {
    const auto it = std::find_if(results.begin(), results.end(), [&](const auto& r) { return r.sequence == seq; });
    if (it->scenario.empty()) continue;
    auto s = std::find_if(scenarios.begin(), scenarios.end(), [&](const auto& p) { return p.first == it->scenario; });
    if (s == scenarios.end()) s = scenarios.insert(scenarios.end(), {it->scenario, {}});
    s->second.push_back(seq);
  }
  std::string rows;
  for (const auto& [scenario, seqs] : scenarios) {
    if (seqs.size() < 2) continue;
    std::vector<std::vector<double>> ate(methods.size());
    double best = 1e300;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      for (const auto& seq : seqs) {
        const auto* r = Find(results, seq, methods[k]);
        if (r && r->failure.empty() && r->ate_m) ate[k].push_back(r->ate_m->rmse);
      }
      if (!ate[k].empty()) best = std::min(best, Median(ate[k]));
    }
    rows += "| " + scenario + " (" + std::to_string(seqs.size()) + ") |";
    for (const auto& v : ate) {
      if (v.empty()) {
        rows += " n/a |";
        continue;
      }
      const std::string median = Num(Median(v), "%.4f");
      rows += " " + (Median(v) == best ? "**" + median + "**" : median) + " [" +
              Num(*std::min_element(v.begin(), v.end()), "%.4f") + ", " +
              Num(*std::max_element(v.begin(), v.end()), "%.4f") + "]" +
              (v.size() < seqs.size() ? " (" + std::to_string(v.size()) + ")" : std::string()) + " |";
    }
    rows += "\n";
  }
  if (rows.empty()) return {};
  return "\n### ATE RMSE (m) over seeds: median [min, max] per scenario\n\n" +
         Header("scenario (sequences)", methods) + rows;
}

// ATE of `method` over ATE of `reference` on each sequence where both have a positive ATE
std::vector<double> AteRatios(const std::vector<MethodResult>& results, const std::vector<std::string>& sequences,
                              const std::string& method, const std::string& reference) {
  std::vector<double> ratios;
  for (const auto& seq : sequences) {
    const auto* r = Find(results, seq, method);
    const auto* ref = Find(results, seq, reference);
    if (!r || !ref || !r->failure.empty() || !ref->failure.empty() || !r->ate_m || !ref->ate_m) continue;
    if (ref->ate_m->rmse > 0.0) ratios.push_back(r->ate_m->rmse / ref->ate_m->rmse);
  }
  return ratios;
}

double GeometricMean(const std::vector<double>& v) {
  double log_sum = 0.0;
  for (double x : v) log_sum += std::log(std::max(x, 1e-12));
  return std::exp(log_sum / static_cast<double>(v.size()));
}

std::size_t CountAtMost(const std::vector<double>& v, double bound) {
  return static_cast<std::size_t>(std::count_if(v.begin(), v.end(), [bound](double x) { return x <= bound; }));
}

// Each method's ATE against plain vo's and vo+oracle's, sequence by sequence: the seed paper's
// headline is a ratio to ORB-SLAM2's ATE, and the oracle mask bounds what any mask can reach.
std::string RatioTable(const std::vector<MethodResult>& results, const std::vector<std::string>& methods,
                       const std::vector<std::string>& sequences) {
  const bool has_vo = std::find(methods.begin(), methods.end(), "vo") != methods.end();
  const bool has_oracle = std::find(methods.begin(), methods.end(), "vo+oracle") != methods.end();
  if (!has_vo) return {};
  std::string rows;
  for (const auto& m : methods) {
    if (m == "vo") continue;
    const auto to_vo = AteRatios(results, sequences, m, "vo");
    if (to_vo.empty()) continue;
    const std::size_t below = static_cast<std::size_t>(
        std::count_if(to_vo.begin(), to_vo.end(), [](double x) { return x < 1.0; }));
    const std::string n = " / " + std::to_string(to_vo.size());
    rows += "| " + m + " | " + std::to_string(below) + n + " | " + std::to_string(CountAtMost(to_vo, 1.0 / 3.0)) +
            n + " | " + Num(GeometricMean(to_vo), "%.3f") + " |";
    if (has_oracle) {
      const auto to_oracle = AteRatios(results, sequences, m, "vo+oracle");
      const std::string no = " / " + std::to_string(to_oracle.size());
      rows += to_oracle.empty() || m == "vo+oracle"
                  ? " – | – |"
                  : " " + std::to_string(CountAtMost(to_oracle, 1.3)) + no + " | " +
                        Num(GeometricMean(to_oracle), "%.2f") + " |";
    }
    rows += "\n";
  }
  if (rows.empty()) return {};
  std::string md = "\n### ATE against vo and vo+oracle (sequences where both have an ATE)\n\n| method | "
                   "ATE < vo | ATE ≤ ⅓ vo | geometric mean of ATE / vo |";
  md += has_oracle ? " ATE ≤ 1.3 × vo+oracle | geometric mean of ATE / vo+oracle |\n|---|---:|---:|---:|---:|---:|\n"
                   : "\n|---|---:|---:|---:|\n";
  return md + rows;
}

}  // namespace

std::string LeaderboardCsv(const std::vector<MethodResult>& results) {
  std::string csv =
      "sequence,scenario,method,status,ate_rmse_m,ate_mean_m,ate_median_m,ate_max_m,rpe_trans_rmse_m,"
      "rpe_rot_rmse_deg,frames,lost_frames,uninitialised_frames,vo_fps,pipeline_fps,"
      "doa_realtime_factor,doa_mae_deg,doa_miss_rate,doa_false_alarm_rate,zone_precision,"
      "zone_recall,zone_iou,moving_inlier_share\n";
  for (const auto& r : results) {
    const auto stat = [](auto f) { return [f](const ErrorStatistics& s) { return f(s); }; };
    csv += r.sequence + "," + r.scenario + "," + r.method + "," + (r.failure.empty() ? "ok" : "failed") + ",";
    csv += Opt(r.ate_m, stat([](const auto& s) { return s.rmse; })) + ",";
    csv += Opt(r.ate_m, stat([](const auto& s) { return s.mean; })) + ",";
    csv += Opt(r.ate_m, stat([](const auto& s) { return s.median; })) + ",";
    csv += Opt(r.ate_m, stat([](const auto& s) { return s.max; })) + ",";
    csv += Opt(r.rpe_trans_m, stat([](const auto& s) { return s.rmse; })) + ",";
    csv += Opt(r.rpe_rot_deg, stat([](const auto& s) { return s.rmse; })) + ",";
    csv += std::to_string(r.frames) + "," + std::to_string(r.lost_frames) + "," +
           std::to_string(r.uninitialised_frames) + ",";
    csv += Num(r.vo_fps) + "," + Num(r.pipeline_fps) + ",";
    csv += (r.doa ? Num(r.doa_realtime_factor) : std::string()) + ",";
    const bool has_mae = r.doa && r.doa->matched > 0;
    csv += (has_mae ? Num(r.doa->mae_deg) : std::string()) + ",";
    csv += Opt(r.doa, [](const DoaMetrics& m) { return m.miss_rate; }) + ",";
    csv += Opt(r.doa, [](const DoaMetrics& m) { return m.false_alarm_rate; }) + ",";
    const MaskScores zones = r.zones.value_or(MaskScores{});  // all ratios absent without zones
    csv += Opt(zones.Precision(), [](double v) { return v; }) + ",";
    csv += Opt(zones.Recall(), [](double v) { return v; }) + ",";
    csv += Opt(zones.Iou(), [](double v) { return v; }) + ",";
    csv += Opt(r.moving_inlier_share, [](double v) { return v; }) + "\n";
  }
  return csv;
}

std::string LeaderboardMarkdown(const std::vector<MethodResult>& results,
                                const std::vector<std::string>& methods) {
  const auto sequences = Sequences(results);
  std::string md = "### ATE RMSE (m), SE(3)-aligned, per sequence\n\n" + Header("sequence", methods);
  for (const auto& seq : sequences) {
    double best = 1e300;
    for (const auto& m : methods) {
      const auto* r = Find(results, seq, m);
      if (r && r->ate_m) best = std::min(best, r->ate_m->rmse);
    }
    md += "| " + seq + " |";
    for (const auto& m : methods) {
      const auto* r = Find(results, seq, m);
      if (!r) {
        md += " |";
      } else if (!r->failure.empty()) {
        md += " failed |";
      } else if (!r->ate_m) {
        md += " n/a |";
      } else {
        const std::string cell = Num(r->ate_m->rmse, "%.4f");
        md += r->ate_m->rmse == best ? " **" + cell + "** |" : " " + cell + " |";
      }
    }
    md += "\n";
  }
  md += SeedTable(results, methods, sequences);
  md += RatioTable(results, methods, sequences);

  // speed per method: median over the sequences it ran on
  md += "\n### Speed (median over sequences)\n\n| method | VO frames/s (1 thread) | pipeline "
        "frames/s | DOA real-time factor | lost frames | frames before initialisation |\n"
        "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& m : methods) {
    std::vector<double> vo, pipe, rtf;
    std::size_t lost = 0, uninitialised = 0, frames = 0;
    for (const auto& r : results) {
      if (r.method != m || !r.failure.empty()) continue;
      vo.push_back(r.vo_fps);
      pipe.push_back(r.pipeline_fps);
      if (r.doa) rtf.push_back(r.doa_realtime_factor);
      lost += r.lost_frames;
      uninitialised += r.uninitialised_frames;
      frames += r.frames;
    }
    if (vo.empty()) continue;
    md += "| " + m + " | " + Num(Median(vo), "%.1f") + " | " + Num(Median(pipe), "%.1f") + " | " +
          (rtf.empty() ? std::string("–") : Num(Median(rtf), "%.4f")) + " | " +
          std::to_string(lost) + " / " + std::to_string(frames) + " | " + std::to_string(uninitialised) +
          " / " + std::to_string(frames) + " |\n";
  }

  // DOA metrics per method that produces DOA, mean over sequences
  std::string doa_rows;
  for (const auto& m : methods) {
    std::vector<double> mae, miss, far, fas;
    for (const auto& r : results) {
      if (r.method != m || !r.doa) continue;
      if (r.doa->matched) mae.push_back(r.doa->mae_deg);
      miss.push_back(r.doa->miss_rate);
      far.push_back(r.doa->false_alarm_rate);
      fas.push_back(r.doa->false_alarms_per_s);
    }
    if (miss.empty()) continue;
    const auto mean = [](const std::vector<double>& v) {
      double s = 0.0;
      for (double x : v) s += x;
      return s / static_cast<double>(v.size());
    };
    doa_rows += "| " + m + " | " + (mae.empty() ? std::string("n/a") : Num(mean(mae), "%.2f")) +
                " | " + Num(100.0 * mean(miss), "%.1f") + " | " + Num(100.0 * mean(far), "%.1f") +
                " | " + Num(mean(fas), "%.2f") + " |\n";
  }
  if (!doa_rows.empty()) {
    md += "\n### DOA (gate 30°, mean over sequences)\n\n| method | MAE (°) | miss (%) | false "
          "alarms (% of truths) | false alarms / s |\n|---|---:|---:|---:|---:|\n" + doa_rows;
  }

  // sound zones and inliers on moving objects
  std::string zone_rows;
  for (const auto& m : methods) {
    for (const auto& r : results) {
      if (r.method != m || (!r.zones && !r.moving_inlier_share)) continue;
      const MaskScores zones = r.zones.value_or(MaskScores{});
      const auto percent = [](const std::optional<double>& v, const char* format) {
        return v ? Num(100.0 * *v, format) : std::string("–");
      };
      zone_rows += "| " + r.sequence + " | " + m + " | " + percent(zones.Recall(), "%.1f") + " | " +
                   percent(zones.Precision(), "%.1f") + " | " + percent(zones.Iou(), "%.1f") +
                   " | " + percent(r.moving_inlier_share, "%.2f") + " |\n";
    }
  }
  if (!zone_rows.empty()) {
    md += "\n### Masks against sounding robots, and inliers on moving objects\n\n| sequence | "
          "method | zone recall (%) | zone precision (%) | zone IoU (%) | inliers on moving "
          "objects (%) |\n|---|---|---:|---:|---:|---:|\n" + zone_rows;
  }
  return md;
}

}  // namespace doaslam::eval
