// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/report.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <regex>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "doaslam/eval/leaderboard.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::eval {
namespace {

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto pos = text.find(part); pos != std::string::npos; pos = text.find(part, pos + 1)) ++n;
  return n;
}

ReportSequence MakeSequence() {
  ReportSequence seq{.name = "mo1"};
  Trajectory est;
  for (int i = 0; i < 60; ++i) {
    StampedPose p{.t_s = 10.0 + i / 30.0};
    p.world_from_body.translation() = Eigen::Vector3d(std::cos(i * 0.05), std::sin(i * 0.05), 0.3);
    seq.groundtruth.push_back(p);
    p.world_from_body.translation() += Eigen::Vector3d(0.01 * i / 60.0, 0, 0);
    est.push_back(p);
  }
  seq.estimates = {{"vo", est}};
  seq.ate = {{"vo", ComputeAte(seq.groundtruth, est)}};
  dataset::DoaWeightTable map{.weights = Eigen::MatrixXf::Zero(72, 250)};
  for (int i = 0; i < 72; ++i) map.azimuth_deg.push_back(-180.0 + 5.0 * (i + 1));
  for (int k = 0; k < 250; ++k) {
    map.t_s.push_back(10.0 + 0.008 * k);
    map.weights(40, k) = 1.0f;
    seq.doa_groundtruth.push_back({10.0 + 0.008 * k, 1, 25.0, 0.0, 2.0});
  }
  seq.doa = map;
  seq.doa_method = "dprtf";
  seq.sample_frame = cv::Mat(120, 160, CV_8UC3, cv::Scalar(40, 80, 120));
  seq.sample_caption = "frame 30 with sound zones";
  return seq;
}

std::string MakeReport() {
  MethodResult r{.sequence = "mo1", .method = "vo", .ate_m = ComputeStatistics({0.01, 0.02}),
                 .frames = 60, .vo_fps = 70.0, .pipeline_fps = 65.0};
  return ReportHtml("doaslam leaderboard", LeaderboardMarkdown({r}, {"vo"}), {MakeSequence()});
}

TEST(Report, SelfContainedWithTablesPlotsAndFrame) {
  const std::string html = MakeReport();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Count(html, "<svg"), 3u);          // trajectory, ATE over time, DOA map
  EXPECT_EQ(Count(html, "<polyline"), 3u);     // ground truth + vo, vo's ATE
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 2u);  // heat map and the sample frame
  EXPECT_NE(html.find("<th>vo</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>mo1</td>"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // nothing loaded from elsewhere
  EXPECT_EQ(html.find("nan"), std::string::npos);
  EXPECT_EQ(Count(html, "<circle"), 250u);     // ground-truth DOA track over the heat map
}

TEST(Report, TextLinesBecomeEscapedParagraphs) {
  const std::string html = ReportHtml("t", "Runs made by a <b> build.\n\n### Head\n\n| x |\n|---|\n| 1 |\n", {});
  EXPECT_NE(html.find("<p>Runs made by a &lt;b&gt; build.</p>\n<h3>Head</h3>\n<table>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<p></p>"), std::string::npos);
  EXPECT_NE(html.find("<td>1</td>"), std::string::npos);
}

// Opens the report in headless Chromium (Debian's chromium package): it must load, keep its plots
// in the rendered DOM, and paint a page that is not blank. scripts/setup.sh installs chromium with
// the other packages, so a machine set up by it has one: a missing browser fails the test rather
// than skipping it, which would leave the report unchecked without anyone noticing.
TEST(Report, RendersInHeadlessChromium) {
  const std::string chromium = DOASLAM_CHROMIUM;  // found by CMake
  ASSERT_FALSE(chromium.empty())
      << "chromium was not found at configure time: install the Debian package chromium "
         "(scripts/setup.sh does), then configure the build again";
  doaslam::testing::TempDir tmp;
  const auto page = tmp.Write("report.html", MakeReport());
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-sync"
      " --disable-background-networking --disable-component-update --user-data-dir=" +
      (tmp.Path() / "profile").string();
  const std::string dump = tmp.Path().string() + "/dom.html";
  const std::string shot = tmp.Path().string() + "/shot.png";
  const std::string url = "file://" + page.string();
  ASSERT_EQ(std::system((chromium + flags + " --dump-dom " + url + " > " + dump + " 2>/dev/null").c_str()), 0);
  ASSERT_EQ(std::system((chromium + flags + " --window-size=1400,1800 --screenshot=" + shot +
                         " " + url + " > /dev/null 2>&1").c_str()), 0);
  std::ifstream in(dump);
  const std::string dom((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(Count(dom, "<svg"), 3u) << dom.substr(0, 500);
  EXPECT_NE(dom.find("<table>"), std::string::npos);
  const cv::Mat png = cv::imread(shot);
  ASSERT_FALSE(png.empty());
  cv::Scalar mean, stddev;
  cv::meanStdDev(png, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << "the screenshot is blank";
}

}  // namespace
}  // namespace doaslam::eval
