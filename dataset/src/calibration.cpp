// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/calibration.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "atomic_file.hpp"
#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "rigid_transform.hpp"
#include "text_lines.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset {

namespace {

// the camera block: intrinsics, depth scale and depth sigma
void ReadCamera(const detail::YamlNode& node, Calibration& calibration) {
  node.RequireMap({"width", "height", "fx", "fy", "cx", "cy", "distortion", "depth_scale",
                   "depth_disparity_sigma_px"});
  PinholeCamera& camera = calibration.camera;
  camera = {
      .width = node.Int("width"),
      .height = node.Int("height"),
      .fx = node.Double("fx"),
      .fy = node.Double("fy"),
      .cx = node.Double("cx"),
      .cy = node.Double("cy"),
  };
  if (node.Has("distortion")) {
    const auto k = node.Child("distortion").Doubles(5);
    std::copy(k.begin(), k.end(), camera.distortion.begin());
  }
  if (node.Has("depth_scale")) calibration.depth_scale = node.Double("depth_scale");
  if (node.Has("depth_disparity_sigma_px")) {
    calibration.depth_disparity_sigma_px = node.Double("depth_disparity_sigma_px");
  }
}

ArrayGeometry ReadArray(const detail::YamlNode& node) {
  node.RequireMap({"name", "mic_positions_m"});
  const std::string name = node.Has("name") ? node.String("name") : "custom";
  ArrayGeometry array;
  if (!node.Has("mic_positions_m")) {
    try {
      array = BuiltinArray(name);
    } catch (const InputError& e) {
      throw InputError(node.Where() + e.what() + "; give mic_positions_m for a custom array");
    }
  } else {
    const auto mics = node.Child("mic_positions_m").Items();
    array = {.name = name, .mic_positions_m = Eigen::Matrix3Xd(3, static_cast<Eigen::Index>(mics.size()))};
    for (std::size_t i = 0; i < mics.size(); ++i) {
      const auto p = mics[i].Doubles(3);
      array.mic_positions_m.col(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  }
  return array;
}

std::string Num(double x) { return detail::FormatExact(x); }

bool NameHas(std::string name, const char* a, const char* b) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name.find(a) != std::string::npos || name.find(b) != std::string::npos;
}

// runs a part's Validate(), naming the field at fault by its key path below `key`
template <typename Check>
void Within(const std::string& key, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw ConfigError(e.what(), e.Field().empty() ? key : key + "." + e.Field());
  }
}

// the node of the deepest key of `path` ("audio.channels") that `node` has
detail::YamlNode DeepestKey(const detail::YamlNode& node, std::string_view path) {
  const std::string_view key = path.substr(0, path.find('.'));
  if (key.empty() || !node.Has(key)) return node;
  return DeepestKey(node.Child(key), path.substr(std::min(path.size(), key.size() + 1)));
}

// a Validate() error of a file's contents, at the line of its key
[[noreturn]] void ThrowAtKey(const detail::YamlNode& root, const ConfigError& e) {
  throw InputError(DeepestKey(root, e.Field()).Where() + e.what());
}

}  // namespace

void AudioFormat::Validate() const {
  DOASLAM_CHECK_RANGE("AudioFormat", sample_rate_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  DOASLAM_CHECK_OPTION("AudioFormat", channels, channels > 0);
}

void Calibration::Validate() const {
  Within("camera", [&] {
    camera.Validate();
    DOASLAM_CHECK_RANGE("Calibration", depth_scale, kMinDepthScale, kMaxDepthScale);
    DOASLAM_CHECK_OPTION("Calibration", depth_disparity_sigma_px,
                         depth_disparity_sigma_px > 0 && depth_disparity_sigma_px <= 100);
  });
  if (array) Within("array", [&] { array->Validate(); });
  if (audio) {
    Within("audio", [&] { audio->Validate(); });
    if (array && array->NumMics() != audio->channels) {
      throw ConfigError("Calibration: audio has " + std::to_string(audio->channels) +
                            " channels but the array has " + std::to_string(array->NumMics()) +
                            " microphones",
                        "audio.channels");
    }
  }
  if (!detail::IsRigid(cam_from_array.matrix())) {
    throw ConfigError("Calibration: cam_from_array is not a rigid transform (finite, orthonormal "
                      "rotation with det +1, last row 0 0 0 1)",
                      "T_cam_array");
  }
}

Calibration ReadCalibration(const std::filesystem::path& file) {
  const auto root = detail::LoadYamlFile(file);
  root.RequireMap({"camera", "audio", "array", "T_cam_array"});
  Calibration calibration;
  ReadCamera(root.Child("camera"), calibration);
  if (root.Has("audio")) {
    const auto audio = root.Child("audio");
    audio.RequireMap({"sample_rate_hz", "channels"});
    calibration.audio = AudioFormat{.sample_rate_hz = audio.Double("sample_rate_hz"),
                                    .channels = audio.Int("channels")};
  }
  if (root.Has("array")) calibration.array = ReadArray(root.Child("array"));
  if (root.Has("T_cam_array")) {
    calibration.cam_from_array = detail::ReadRigidTransform(root.Child("T_cam_array"));
  }
  try {
    calibration.Validate();
  } catch (const ConfigError& e) {
    ThrowAtKey(root, e);
  }
  return calibration;
}

ArrayGeometry ReadArrayGeometry(const std::filesystem::path& file) {
  const auto root = detail::LoadYamlFile(file);
  root.RequireMap({"camera", "audio", "array", "T_cam_array"});
  if (!root.Has("array")) {
    throw InputError(root.Where() + "missing key 'array' (the microphone geometry block)");
  }
  const ArrayGeometry array = ReadArray(root.Child("array"));
  try {
    Within("array", [&] { array.Validate(); });
  } catch (const ConfigError& e) {
    ThrowAtKey(root, e);
  }
  return array;
}

void WriteCalibration(const std::filesystem::path& file, const Calibration& calibration) {
  calibration.Validate();
  const auto& cam = calibration.camera;
  std::string text = "# doaslam calibration (sequence format version 1)\ncamera:\n";
  text += "  width: " + std::to_string(cam.width) + "\n";
  text += "  height: " + std::to_string(cam.height) + "\n";
  text += "  fx: " + Num(cam.fx) + "\n  fy: " + Num(cam.fy) + "\n";
  text += "  cx: " + Num(cam.cx) + "\n  cy: " + Num(cam.cy) + "\n";
  text += "  distortion: [";
  for (std::size_t i = 0; i < cam.distortion.size(); ++i) {
    text += (i ? ", " : "") + Num(cam.distortion[i]);
  }
  text += "]  # k1, k2, p1, p2, k3\n";
  text += "  depth_scale: " + Num(calibration.depth_scale) + "  # depth PNG units per metre\n";
  text += "  depth_disparity_sigma_px: " + Num(calibration.depth_disparity_sigma_px) +
          "  # sigma of a depth's disparity bf/depth\n";
  if (calibration.audio) {
    text += "audio:\n  sample_rate_hz: " + Num(calibration.audio->sample_rate_hz) +
            "\n  channels: " + std::to_string(calibration.audio->channels) + "\n";
  }
  if (calibration.array) {
    text += "array:  # array frame: x forward, y left, z up\n  name: " +
            detail::YamlQuote(calibration.array->name) + "\n  mic_positions_m:\n";
    const auto& mics = calibration.array->mic_positions_m;
    for (Eigen::Index i = 0; i < mics.cols(); ++i) {
      text += "    - [" + Num(mics(0, i)) + ", " + Num(mics(1, i)) + ", " + Num(mics(2, i)) + "]\n";
    }
  }
  text += "# pose of the array frame in the camera optical frame (x right, y down, z forward), "
          "row-major 4x4\nT_cam_array: [";
  const Eigen::Matrix4d T = calibration.cam_from_array.matrix();
  for (int r = 0; r < 4; ++r) {
    text += r ? ",\n              " : "";
    for (int c = 0; c < 4; ++c) text += (c ? ", " : "") + Num(T(r, c));
  }
  text += "]\n";
  detail::WriteFileAtomic(file, text);
}

Calibration TumDefaultCalibration(const std::filesystem::path& folder, std::string* note) {
  Calibration calibration;
  calibration.camera = PinholeCamera{};  // ROS default 525/525/319.5/239.5
  const std::string name = std::filesystem::absolute(folder).lexically_normal().filename().string();
  const std::string base = name.empty()
                               ? std::filesystem::absolute(folder).parent_path().filename().string()
                               : name;
  std::string chosen;
  if (NameHas(base, "freiburg1", "fr1")) {
    calibration.camera = {.fx = 517.3, .fy = 516.5, .cx = 318.6, .cy = 255.3,
                          .distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633}};
    chosen = "the TUM freiburg1 intrinsics (chosen by folder name)";
  } else if (NameHas(base, "freiburg2", "fr2")) {
    calibration.camera = {.fx = 520.9, .fy = 521.0, .cx = 325.1, .cy = 249.7,
                          .distortion = {0.2312, -0.7849, -0.0033, -0.0001, 0.9172}};
    chosen = "the TUM freiburg2 intrinsics (chosen by folder name; depth scale 5000, "
             "not ORB-SLAM2's corrected 5208)";
  } else if (NameHas(base, "freiburg3", "fr3")) {
    calibration.camera = {.fx = 535.4, .fy = 539.2, .cx = 320.1, .cy = 247.6};
    chosen = "the TUM freiburg3 intrinsics (chosen by folder name)";
  }
  if (note) {
    *note = chosen.empty()
                ? "warning: no calibration.yaml in '" + folder.string() +
                      "'; using the ROS default intrinsics fx=fy=525, cx=319.5, cy=239.5 "
                      "(pass --calibration FILE to override)"
                : "no calibration.yaml; using " + chosen;
  }
  return calibration;
}

}  // namespace doaslam::dataset
