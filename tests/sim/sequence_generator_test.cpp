// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// End-to-end scenario to sequence: determinism, ground truth consistency, audio direction.
#include "doaslam/sim/sequence_generator.hpp"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <complex>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "doaslam/audio/stft.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/renderer.hpp"
#include "doaslam/sim/scenario_audio.hpp"
#include "doaslam/sim/scenario_motion.hpp"
#include "doaslam/sim/scene_model.hpp"
#include "doaslam/sim/trajectory_sampling.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::sim {
namespace {

namespace fs = std::filesystem;
using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::TempDir;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// one box robot crossing the view of a static rig; 160 x 120 at 10 Hz for one second
constexpr const char* kScenario = R"(name: crossing
duration_s: 1.0
seed: 5
room: {size_m: [6, 5, 3], t60_s: 0.3}
clutter:
  - {kind: box, position_m: [1, 4], size_m: [0.5, 0.5, 0.8]}
robots:
  - name: crosser
    model: box
    size_m: [0.4, 0.3, 0.4]
    motion: {path: {points: [[2.2, 3.5], [4.0, 3.5]], speed_mps: 0.4}}
rig:
  camera_pitch_deg: 5
  motion: {static: {position_m: [3, 1], yaw_deg: 90}}
camera: {width: 160, height: 120, fovy_deg: 60, rate_hz: 10}
audio: {ambient_db_spl: 20}
)";

std::map<std::string, std::string> FolderContents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = content.str();
  }
  return files;
}

class SequenceGeneratorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    scenario_ = new dataset::Scenario(dataset::ParseScenario(kScenario, "crossing.yaml", {}));
    GenerateSequence(*scenario_, dir_->Path() / "a", {.num_threads = 2});
  }
  static void TearDownTestSuite() {
    delete scenario_;
    delete dir_;
  }
  static fs::path Seq() { return dir_->Path() / "a"; }

  static TempDir* dir_;
  static dataset::Scenario* scenario_;
};

TempDir* SequenceGeneratorTest::dir_ = nullptr;
dataset::Scenario* SequenceGeneratorTest::scenario_ = nullptr;

TEST_F(SequenceGeneratorTest, WritesEveryFile) {
  for (const char* name : {"sequence.yaml", "calibration.yaml", "rgb.txt", "depth.txt", "mask.txt",
                           "groundtruth.txt", "audio.wav", "audio.txt", "doa_groundtruth.txt",
                           "objects.yaml", "objects/1.txt", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(Seq() / name)) << name;
  }
  EXPECT_EQ(dataset::ReadTumTrajectory(Seq() / "groundtruth.txt").size(), 10u);
  const AudioSignal audio = dataset::ReadWav(Seq() / "audio.wav");
  EXPECT_EQ(audio.NumChannels(), 7);
  EXPECT_EQ(audio.NumFrames(), 16000);
}

TEST_F(SequenceGeneratorTest, SameSeedGivesByteIdenticalFiles) {
  // a second run with another thread count must not change a byte
  GenerateSequence(*scenario_, dir_->Path() / "b", {.num_threads = 1});
  const auto a = FolderContents(Seq()), b = FolderContents(dir_->Path() / "b");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, content] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == content) << name << " differs";
  }
  dataset::Scenario other = *scenario_;
  other.seed = 6;
  GenerateSequence(other, dir_->Path() / "c", {.audio = false});
  EXPECT_FALSE(FolderContents(dir_->Path() / "c").at("rgb/0.000000.png") ==
               a.at("rgb/0.000000.png"));
}

TEST_F(SequenceGeneratorTest, DepthNoiseIsOptIn) {
  dataset::Scenario noisy = *scenario_;
  noisy.camera.depth_noise = true;
  GenerateSequence(noisy, dir_->Path() / "noisy", {.audio = false});
  const cv::Mat clean = dataset::ReadUint16(Seq() / "depth/0.500000.png");
  const cv::Mat rough = dataset::ReadUint16(dir_->Path() / "noisy/depth/0.500000.png");
  EXPECT_GT(cv::norm(clean, rough, cv::NORM_L1), 0.0);
  EXPECT_LE(cv::countNonZero(rough), cv::countNonZero(clean));
  cv::Mat difference;
  cv::absdiff(clean, rough, difference);
  EXPECT_LT(cv::mean(difference, rough > 0)[0], 30.0);  // mm
}

TEST_F(SequenceGeneratorTest, GroundTruthMatchesTheMotionAndTheMask) {
  const ScenarioMotion motion = PlanScenarioMotion(*scenario_);
  const auto gt = dataset::ReadTumTrajectory(Seq() / "groundtruth.txt");
  const auto object = dataset::ReadTumTrajectory(Seq() / "objects/1.txt");
  const auto calibration = dataset::ReadCalibration(Seq() / "calibration.yaml");
  const auto masks = dataset::ReadTumList(Seq() / "mask.txt");
  ASSERT_EQ(masks.size(), gt.size());
  int frames_with_robot = 0;
  for (std::size_t k = 0; k < gt.size(); ++k) {
    EXPECT_TRUE(gt[k].world_from_body.isApprox(motion.WorldFromCam(gt[k].t_s), 1e-6));
    EXPECT_TRUE(object[k].world_from_body.isApprox(motion.WorldFromRobot(0, gt[k].t_s), 1e-6));
    // the robot centre projects onto a pixel of its own mask
    const Eigen::Vector3d c =
        gt[k].world_from_body.inverse() * object[k].world_from_body.translation();
    const Eigen::Vector2d uv = calibration.camera.Project(c);
    const cv::Mat mask = dataset::ReadUint16(Seq() / masks[k].path);
    if (uv.x() >= 0 && uv.x() < 160 && uv.y() >= 0 && uv.y() < 120) {
      EXPECT_EQ(mask.at<std::uint16_t>(static_cast<int>(uv.y()), static_cast<int>(uv.x())), 1);
      ++frames_with_robot;
    }
  }
  EXPECT_GE(frames_with_robot, 5);
}

TEST_F(SequenceGeneratorTest, DoaGroundTruthAgreesWithTrajectoriesAndTCamArray) {
  const auto labels = dataset::ReadDoaGroundTruth(Seq() / "doa_groundtruth.txt");
  const auto gt = dataset::ReadTumTrajectory(Seq() / "groundtruth.txt");
  const auto object = dataset::ReadTumTrajectory(Seq() / "objects/1.txt");
  const auto cam_from_array = dataset::ReadCalibration(Seq() / "calibration.yaml").cam_from_array;
  // hop 128 at 16 kHz, stamped at frame centres; the robot moves for the whole second
  ASSERT_EQ(labels.size(), (16000u - 256u) / 128u + 1u);
  EXPECT_DOUBLE_EQ(labels[0].t_s, 128.0 / 16000.0);
  EXPECT_DOUBLE_EQ(labels[1].t_s - labels[0].t_s, 128.0 / 16000.0);
  for (const auto& label : labels) {
    if (label.t_s > gt.back().t_s) break;  // object poses are written at video times
    const Eigen::Isometry3d world_from_array = PoseAt(gt, label.t_s) * cam_from_array;
    const Eigen::Vector3d p = world_from_array.inverse() * PoseAt(object, label.t_s).translation();
    EXPECT_EQ(label.source_id, 1);
    EXPECT_NEAR(label.range_m, p.norm(), 1e-3);
    EXPECT_NEAR(label.azimuth_deg, std::atan2(p.y(), p.x()) / kDegToRad, 0.05);
    EXPECT_NEAR(label.elevation_deg, std::asin(p.z() / p.norm()) / kDegToRad, 0.05);
  }
}

// steered response power (PHAT) over azimuth at the labelled elevation, 0.25 s blocks
TEST_F(SequenceGeneratorTest, LoudestDirectionAgreesWithTheGroundTruth) {
  const AudioSignal audio = dataset::ReadWav(Seq() / "audio.wav");
  const auto labels = dataset::ReadDoaGroundTruth(Seq() / "doa_groundtruth.txt");
  const ArrayGeometry array = AzureKinectArray();
  const StftOptions options;
  for (int block = 0; block < 4; ++block) {
    Stft stft(7, options);
    std::vector<Eigen::MatrixXcf> frames;
    stft.Push(audio.samples.middleCols(block * 4000, 4000),
              [&](const Eigen::MatrixXcf& spectrum, double) { frames.push_back(spectrum); });
    double az_sum = 0.0, el_sum = 0.0;
    int count = 0;
    for (const auto& l : labels) {
      if (l.t_s >= block * 0.25 && l.t_s < (block + 1) * 0.25) {
        az_sum += l.azimuth_deg;
        el_sum += l.elevation_deg;
        ++count;
      }
    }
    const double az_true = az_sum / count, el = el_sum / count * kDegToRad;
    double best_power = -1.0, best_az = 0.0;
    for (int a = -180; a < 180; a += 2) {
      const Eigen::Vector3d d(std::cos(el) * std::cos(a * kDegToRad),
                              std::cos(el) * std::sin(a * kDegToRad), std::sin(el));
      double power = 0.0;
      for (const auto& X : frames) {
        // PHAT weighting from 500 Hz up, where the 8 cm aperture resolves directions
        for (int b = 7; b < options.NumBins(); ++b) {
          const double w = 2.0 * std::numbers::pi * options.BinFrequency_hz(options.first_bin + b);
          std::complex<double> y = 0.0;
          for (int m = 0; m < 7; ++m) {
            const double t_m = -d.dot(array.mic_positions_m.col(m)) / 343.0;
            const std::complex<double> x(X(m, b));
            y += x / std::max(std::abs(x), 1e-12) * std::polar(1.0, w * t_m);
          }
          power += std::norm(y);
        }
      }
      if (power > best_power) {
        best_power = power;
        best_az = a;
      }
    }
    EXPECT_NEAR(std::remainder(best_az - az_true, 360.0), 0.0, 5.0) << "block " << block;
  }
}

// the procedural textures give ORB something to find on the robots too (issue 4, item 3)
TEST(SequenceGenerator, OrbFeaturesLandOnTheRobot) {
  dataset::Scenario s = dataset::ParseScenario(kScenario, "crossing.yaml", {});
  s.camera.width = 320;
  s.camera.height = 240;
  s.robots[0].motion = {.kind = dataset::MotionKind::kStatic,
                        .waypoints = {{.xy_m = {3.0, 2.4}, .yaw_deg = 30.0}}};
  const ScenarioMotion motion = PlanScenarioMotion(s);
  Renderer renderer(BuildSceneModel(s));
  renderer.SetBodyPose(0, motion.WorldFromRobot(0, 0.0));
  renderer.SetCameraPose(motion.WorldFromCam(0.0));
  RenderedFrame frame;
  renderer.Render(&frame);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat gray;
  cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
  cv::ORB::create(1000)->detect(gray, keypoints);
  int on_robot = 0;
  for (const auto& k : keypoints) {
    on_robot += frame.instance_ids.at<std::uint16_t>(cvRound(k.pt.y), cvRound(k.pt.x)) == 1;
  }
  EXPECT_GT(keypoints.size(), 300u);
  EXPECT_GE(on_robot, 15) << "of " << keypoints.size();
}

TEST(SequenceGenerator, BadInputWritesNothing) {
  TempDir dir;
  dataset::Scenario s = dataset::ParseScenario(kScenario, "crossing.yaml", {});
  s.duration_s = 0.0;
  ExpectErrorContaining<InputError>([&] { GenerateSequence(s, dir.Path() / "x"); }, {"duration_s"});
  EXPECT_TRUE(fs::is_empty(dir.Path()));
  s.duration_s = 0.2;
  fs::create_directory(dir.Path() / "exists");
  ExpectErrorContaining<IoError>([&] { GenerateSequence(s, dir.Path() / "exists"); }, {"--force"});
  EXPECT_TRUE(fs::is_empty(dir.Path() / "exists"));
}

// MuJoCo 2.2.2's rendering context holds 100 textures; the 101st would be drawn with another
// texture's name (mjr_makeContext writes past mjrContext::texture[100]), so it is refused.
TEST(SequenceGenerator, ScenesBeyondTheRenderersHundredTexturesAreRefused) {
  TempDir dir;
  // 5 textures: floor, ceiling and walls, the clutter box, the box robot
  dataset::Scenario s = dataset::ParseScenario(kScenario, "crossing.yaml", {});
  const dataset::RobotSpec box = s.robots[0];
  dataset::RobotSpec spark = box, agv = box, cylinder = box;
  spark.model = dataset::RobotModel::kSparkT;  // a body and its tracks: 2
  agv.model = dataset::RobotModel::kAgv;       // a body and its deck: 2
  cylinder.model = dataset::RobotModel::kCylinder;
  for (int i = 0; i < 46; ++i) s.robots.push_back(spark);
  s.robots.push_back(agv);
  s.robots.push_back(cylinder);
  EXPECT_NO_THROW(CheckSceneTextures(s));
  const SceneModel scene = BuildSceneModel(s);
  EXPECT_EQ(scene.textures.size(), 100u);
  EXPECT_NO_THROW(Renderer{scene});
  s.robots.push_back(box);
  ExpectErrorContaining<InputError>(
      [&] { GenerateSequence(s, dir.Path() / "x"); },
      {"crossing.yaml: the scene needs 101 textures (3 for the room, 1 per clutter item and per "
       "box or cylinder robot, 2 per spark-t or agv); MuJoCo 2.2.2's renderer holds at most 100: "
       "use fewer robots or clutter items"});
  EXPECT_TRUE(fs::is_empty(dir.Path()));
}

// Audio the simulator cannot produce is refused before the first frame is rendered: the
// progress callback is never called and nothing is written.
TEST(SequenceGenerator, AudioItCannotSimulateFailsBeforeRendering) {
  TempDir dir;
  const dataset::Scenario good = dataset::ParseScenario(kScenario, "crossing.yaml", {});
  int frames_rendered = 0;
  const GenerateOptions options{.progress = [&](int done, int) { frames_rendered = done; }};
  auto expect_refused = [&](const dataset::Scenario& s, std::vector<std::string> message) {
    ExpectErrorContaining<InputError>([&] { GenerateSequence(s, dir.Path() / "x", options); },
                                      std::move(message));
    EXPECT_EQ(frames_rendered, 0);
    EXPECT_TRUE(fs::is_empty(dir.Path()));
  };
  // Sabine: alpha = 0.161 V / (S T60) = 0.161 * 90 / (126 * 0.05) = 2.3 > 1
  dataset::Scenario s = good;
  s.room.t60_s = 0.05;
  expect_refused(s, {"t60_s = 0.05 is impossible for a", "needs absorption"});
  s = good;
  s.audio.sample_rate_hz = 16000.5;
  expect_refused(s, {"audio sample_rate_hz = 16000.5", "whole number of hertz in [250, 384000]"});
  s.audio.sample_rate_hz = 200.0;
  expect_refused(s, {"audio sample_rate_hz = 200"});
  s = good;
  s.audio.ambient_db_spl = 120.0;
  expect_refused(s, {"audio ambient_db_spl = 120 must be at most 100 dB SPL"});
  // an array that T_cam_array puts 5 m above the camera (cam -y; 0.5 + 5 cos 5° = 5.48 m), through
  // the ceiling; or 0.6 m ahead of it (cam z) on a rig driving at 3.6 m/s towards the wall y = 5
  // from y = 1: its front microphone passes the wall when the rig's centre (0.25 m behind the
  // camera, 0.85 m behind the array) passes about y = 4.15, at t = 0.875 s; the synthesis samples
  // the array every 0.01 s from t = -0.1 s
  using Translation = std::array<const char*, 3>;  // of the array in the camera frame, m
  auto with_array = [](const Translation& cam_t_array, const std::string& motion) {
    std::string text = kScenario;
    const std::string rig = "  motion: {static: {position_m: [3, 1], yaw_deg: 90}}";
    text.replace(text.find(rig), rig.size(),
                 std::string("  T_cam_array: [0, -1, 0, ") + cam_t_array[0] + ",  0, 0, -1, " +
                     cam_t_array[1] + ",  1, 0, 0, " + cam_t_array[2] + ",  0, 0, 0, 1]\n" +
                     "  motion: " + motion);
    return dataset::ParseScenario(text, "crossing.yaml", {});
  };
  expect_refused(with_array({"0", "-5", "0"}, "{static: {position_m: [3, 1], yaw_deg: 90}}"),
                 {"crossing.yaml:14: rig.T_cam_array: microphone 0 at pose 0 of its trajectory "
                  "(t = -0.1 s) = (3, 1.68578, 5.48097) m is not strictly inside the room (6, 5, "
                  "3) m"});
  expect_refused(with_array({"0", "0", "0.6"}, "{waypoints: [[0, 3, 1, 90], [1, 3, 4.6, 90]]}"),
                 {"crossing.yaml:14: rig.T_cam_array: microphone 2 at pose 97 of its trajectory "
                  "(t = 0.87 s) = (2.98, 5.01423"});
  EXPECT_NO_THROW(CheckArrayInsideRoom(good, PlanScenarioMotion(good)));
}

}  // namespace
}  // namespace doaslam::sim
