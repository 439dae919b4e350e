// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/scenario.hpp"

#include <cmath>

#include "doaslam/error.hpp"
#include "rigid_transform.hpp"
#include "scenario_fields.hpp"
#include "text_lines.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset {

namespace {

using detail::YamlNode;

// texture periods of the room's surfaces: from a fine pattern to one tile per room side
constexpr double kMinTile_m = 0.01;
constexpr double kMaxTile_m = 50.0;

Eigen::Vector2d Vec2(const YamlNode& node) {
  const auto v = node.Doubles(2);
  return {v[0], v[1]};
}

Eigen::Vector3d Vec3(const YamlNode& node) {
  const auto v = node.Doubles(3);
  return {v[0], v[1], v[2]};
}

// a name given in the file: free text, but not empty (it names the sequence, or the object in
// objects.yaml and in messages)
std::string Name(const YamlNode& node) {
  std::string name = node.String("name");
  if (name.find_first_not_of(" \t") == std::string::npos) {
    throw InputError(node.Child("name").Where() + "expected a name, got an empty one");
  }
  return name;
}

double Positive(const YamlNode& node) {
  const double v = node.Double();
  if (!(v > 0.0)) throw InputError(node.Where() + "expected a positive number");
  return v;
}

// `tiled`: a surface of the room, whose texture repeats every tile_m
SurfaceLook ReadLook(const YamlNode& node, const std::filesystem::path& base_dir, SurfaceLook look,
                     bool tiled) {
  node.RequireMap({"rgb", "texture", "png", "tile_m"});
  if (node.Has("rgb")) {
    const auto rgb = node.Child("rgb");
    look.rgb = Vec3(rgb);
    if (look.rgb.minCoeff() < 0.0 || look.rgb.maxCoeff() > 1.0) {
      throw InputError(rgb.Where() + "colour components must lie in [0, 1]");
    }
  }
  if (node.Has("texture")) {
    try {
      look.texture = ParseTextureKind(node.String("texture"));
    } catch (const InputError& e) {
      throw InputError(node.Child("texture").Where() + e.what());
    }
  }
  if (node.Has("png")) {
    look.png = base_dir / node.String("png");
    if (!std::filesystem::is_regular_file(look.png)) {
      throw InputError(node.Child("png").Where() + "no such file '" + look.png.string() + "'");
    }
  }
  if (node.Has("tile_m")) {
    const auto tile = node.Child("tile_m");
    if (!tiled) {
      throw InputError(tile.Where() + "only the room's walls, floor and ceiling repeat their "
                                      "texture (boxes, shelves, pillars and robots wrap it around "
                                      "each part, posters show it once)");
    }
    look.tile_m = tile.Double();
    if (!(look.tile_m >= kMinTile_m && look.tile_m <= kMaxTile_m)) {
      throw InputError(tile.Where() + tile.node.Scalar() + " must lie in [" +
                       detail::FormatExact(kMinTile_m) + ", " + detail::FormatExact(kMaxTile_m) +
                       "] m");
    }
  }
  return look;
}

RoomSpec ReadRoom(const YamlNode& node, const std::filesystem::path& base_dir) {
  node.RequireMap({"size_m", "walls", "floor", "ceiling", "t60_s", "absorption"});
  RoomSpec room;
  if (node.Has("size_m")) {
    const auto size = node.Child("size_m");
    room.size_m = Vec3(size);
    if (room.size_m.minCoeff() < 1.0 || room.size_m.maxCoeff() > 50.0) {
      throw InputError(size.Where() + "room sides must lie in [1, 50] m");
    }
  }
  if (node.Has("walls")) room.walls = ReadLook(node.Child("walls"), base_dir, room.walls, true);
  if (node.Has("floor")) room.floor = ReadLook(node.Child("floor"), base_dir, room.floor, true);
  if (node.Has("ceiling")) {
    room.ceiling = ReadLook(node.Child("ceiling"), base_dir, room.ceiling, true);
  }
  if (node.Has("t60_s") && node.Has("absorption")) {
    throw InputError(node.Child("absorption").Where() + "give either t60_s or absorption");
  }
  if (node.Has("absorption")) {
    const auto a = node.Child("absorption");
    std::array<double, 6> alpha{};
    if (a.node.IsSequence()) {
      const auto v = a.Doubles(6);
      std::copy(v.begin(), v.end(), alpha.begin());
    } else {
      alpha.fill(a.Double());
    }
    for (double x : alpha) {
      if (!(x > 0.0 && x <= 1.0)) throw InputError(a.Where() + "absorption must lie in (0, 1]");
    }
    room.absorption = alpha;
    room.t60_s.reset();
  } else if (node.Has("t60_s")) {
    room.t60_s = detail::PositiveAtMost(node.Child("t60_s"), detail::kMaxT60_s, "s");
  }
  return room;
}

ClutterSpec ReadClutter(const YamlNode& node, const std::filesystem::path& base_dir,
                        const RoomSpec& room) {
  node.RequireMap({"kind", "position_m", "yaw_deg", "size_m", "wall", "look"});
  ClutterSpec c;
  const std::string kind = node.String("kind");
  const auto size = node.Child("size_m");
  if (kind == "box") {
    c.kind = ClutterKind::kBox;
    c.size_m = Vec3(size);
    c.look = {.rgb = {0.55, 0.4, 0.25}, .texture = TextureKind::kNoise};
  } else if (kind == "shelf") {
    c.kind = ClutterKind::kShelf;
    c.size_m = Vec3(size);
    c.look = {.rgb = {0.6, 0.5, 0.35}, .texture = TextureKind::kBlocks};
  } else if (kind == "pillar") {
    c.kind = ClutterKind::kPillar;
    const Eigen::Vector2d dh = Vec2(size);
    c.size_m = {dh.x(), dh.x(), dh.y()};
    c.look = {.rgb = {0.7, 0.7, 0.7}, .texture = TextureKind::kBlocks};
  } else if (kind == "poster") {
    c.kind = ClutterKind::kPoster;
    const Eigen::Vector2d wh = Vec2(size);
    c.size_m = {wh.x(), 0.0, wh.y()};
    c.wall = node.String("wall");
    c.look = {.rgb = {0.5, 0.5, 0.6}, .texture = TextureKind::kChecker};
  } else {
    throw InputError(node.Child("kind").Where() + "unknown clutter kind '" + kind +
                     "' (known: box, shelf, pillar, poster)");
  }
  if (c.kind != ClutterKind::kPoster && node.Has("wall")) {
    throw InputError(node.Child("wall").Where() + "only posters hang on a wall");
  }
  if (c.size_m.x() <= 0 || c.size_m.z() <= 0 ||
      (c.kind != ClutterKind::kPillar && c.kind != ClutterKind::kPoster && c.size_m.y() <= 0)) {
    throw InputError(size.Where() + "sizes must be positive");
  }
  c.position_m = Vec2(node.Child("position_m"));
  if (node.Has("yaw_deg")) c.yaw_deg = node.Double("yaw_deg");
  if (node.Has("look")) c.look = ReadLook(node.Child("look"), base_dir, c.look, false);
  detail::CheckClutterInside(c, room, node.Where());
  return c;
}

RobotSpec ReadRobot(const YamlNode& node, const std::filesystem::path& base_dir,
                    const RoomSpec& room, int index) {
  node.RequireMap({"name", "model", "size_m", "look", "sound", "motion"});
  RobotSpec r;
  r.name = node.Has("name") ? Name(node) : "robot" + std::to_string(index + 1);
  const std::string model = node.Has("model") ? node.String("model") : "spark-t";
  if (model == "spark-t") {
    r = {.name = r.name,
         .model = RobotModel::kSparkT,
         .size_m = {0.34, 0.28, 0.36},
         .look = {.rgb = {0.85, 0.45, 0.1}, .texture = TextureKind::kBlocks},
         .sound = SoundProfile::kSmallWheeled};
  } else if (model == "agv") {
    r = {.name = r.name,
         .model = RobotModel::kAgv,
         .size_m = {0.9, 0.6, 0.4},
         .look = {.rgb = {0.2, 0.35, 0.7}, .texture = TextureKind::kBlocks},
         .sound = SoundProfile::kLargeWheeled};
  } else if (model == "box" || model == "cylinder") {
    r = {.name = r.name,
         .model = model == "box" ? RobotModel::kBox : RobotModel::kCylinder,
         .size_m = {0.4, 0.4, 0.4},
         .look = {.rgb = {0.3, 0.6, 0.3}, .texture = TextureKind::kBlocks},
         .sound = SoundProfile::kSmallWheeled};
  } else {
    throw InputError(node.Child("model").Where() + "unknown robot model '" + model +
                     "' (known: spark-t, agv, box, cylinder)");
  }
  if (node.Has("size_m")) {
    const auto size = node.Child("size_m");
    r.size_m = Vec3(size);
    if (r.size_m.minCoeff() < 0.05) throw InputError(size.Where() + "sizes must be >= 0.05 m");
  }
  if (node.Has("look")) r.look = ReadLook(node.Child("look"), base_dir, r.look, false);
  if (node.Has("sound")) {
    const auto sound = node.Child("sound");
    const std::string s = sound.String();
    if (s == "silent") {
      r.sound = SoundProfile::kSilent;
    } else if (s == "small-wheeled") {
      r.sound = SoundProfile::kSmallWheeled;
    } else if (s == "large-wheeled") {
      r.sound = SoundProfile::kLargeWheeled;
    } else {
      throw InputError(sound.Where() + "unknown sound profile '" + s +
                       "' (known: silent, small-wheeled, large-wheeled)");
    }
  }
  r.motion = detail::ReadMotion(node.Child("motion"));
  detail::CheckBodyInside(r.motion, r.size_m, room, node.Where());
  return r;
}

RigSpec ReadRig(const YamlNode& node, const RoomSpec& room) {
  node.RequireMap({"size_m", "camera_height_m", "camera_pitch_deg", "T_cam_array", "motion"});
  RigSpec rig;
  if (node.Has("size_m")) {
    rig.size_m = Vec3(node.Child("size_m"));
    if (!(rig.size_m.minCoeff() > 0.0)) {
      throw InputError(node.Child("size_m").Where() + "every side must be > 0 m");
    }
  }
  if (node.Has("camera_height_m")) rig.camera_height_m = Positive(node.Child("camera_height_m"));
  if (node.Has("camera_pitch_deg")) {
    const auto pitch = node.Child("camera_pitch_deg");
    rig.camera_pitch_deg = pitch.Double();
    if (std::abs(rig.camera_pitch_deg) > 80.0) {
      throw InputError(pitch.Where() + "pitch must lie in [-80, 80] degrees");
    }
  }
  rig.array_where = node.Where();
  if (node.Has("T_cam_array")) {
    rig.cam_from_array = detail::ReadRigidTransform(node.Child("T_cam_array"));
    rig.array_where = node.Child("T_cam_array").Where();
  }
  rig.motion = detail::ReadMotion(node.Child("motion"));
  if (rig.camera_height_m >= room.size_m.z()) {
    throw InputError(node.Child("camera_height_m").Where() +
                     "the camera must be below the ceiling");
  }
  detail::CheckBodyInside(rig.motion, rig.size_m, room, node.Where());
  return rig;
}

AudioSpec ReadAudio(const YamlNode& node) {
  node.RequireMap({"sample_rate_hz", "ambient_db_spl", "sensor_noise"});
  AudioSpec audio;
  if (node.Has("sample_rate_hz")) {
    const auto rate = node.Child("sample_rate_hz");
    audio.sample_rate_hz = rate.Double();
    const std::string rule = detail::AudioRateRule(audio.sample_rate_hz);
    if (!rule.empty()) throw InputError(rate.Where() + rate.node.Scalar() + " " + rule);
  }
  if (node.Has("ambient_db_spl")) {
    const auto ambient = node.Child("ambient_db_spl");
    audio.ambient_db_spl = ambient.Double();
    const std::string rule = detail::AmbientRule(audio.ambient_db_spl);
    if (!rule.empty()) throw InputError(ambient.Where() + ambient.node.Scalar() + " " + rule);
  }
  if (node.Has("sensor_noise")) audio.sensor_noise = node.Child("sensor_noise").Bool();
  return audio;
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& source_name,
                       const std::filesystem::path& base_dir) {
  YamlNode root{{}, source_name, ""};
  try {
    root.node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(detail::Where(source_name, e.mark.line + 1) + "YAML syntax error: " + e.msg);
  }
  root.RequireMap(
      {"name", "duration_s", "seed", "room", "clutter", "robots", "rig", "camera", "audio"});
  Scenario s;
  s.source_text = text;
  s.source_name = source_name;
  s.name =
      root.Has("name") ? Name(root) : std::filesystem::path(source_name).stem().string();
  if (root.Has("duration_s")) {
    s.duration_s = detail::PositiveAtMost(root.Child("duration_s"), detail::kMaxDuration_s, "s");
  }
  if (root.Has("seed")) {
    const auto seed = root.Child("seed");
    const long long v = seed.Integer();
    if (v < 0) throw InputError(seed.Where() + "expected an integer >= 0");
    s.seed = static_cast<std::uint64_t>(v);
  }
  s.room =
      ReadRoom(root.Has("room") ? root.Child("room")
                                : YamlNode{YAML::Node(YAML::NodeType::Map), source_name, "room"},
               base_dir);
  if (root.Has("clutter")) {
    for (const auto& item : root.Child("clutter").Items()) {
      s.clutter.push_back(ReadClutter(item, base_dir, s.room));
    }
  }
  if (root.Has("robots")) {
    const auto items = root.Child("robots").Items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      s.robots.push_back(ReadRobot(items[i], base_dir, s.room, static_cast<int>(i)));
    }
  }
  s.rig = ReadRig(root.Child("rig"), s.room);
  if (root.Has("camera")) {
    const auto camera = root.Child("camera");
    s.camera = detail::ReadCameraSpec(camera);
    // 16-bit depth images: the farthest point of the room must fit, at 1 cm steps or finer
    const double far_m = s.room.size_m.norm(), largest = 65535.0 / far_m;
    if (!(s.camera.depth_scale >= 100.0 && s.camera.depth_scale <= largest)) {
      throw InputError((camera.Has("depth_scale") ? camera.Child("depth_scale") : camera).Where() +
                       "depth_scale " + detail::FormatExact(s.camera.depth_scale) +
                       " must lie in [100, " + std::to_string(static_cast<int>(largest)) +
                       "] units per metre: 16-bit depth has to hold the room's " +
                       std::to_string(far_m).substr(0, 4) + " m diagonal");
    }
  }
  if (root.Has("audio")) s.audio = ReadAudio(root.Child("audio"));
  if (s.duration_s * s.camera.rate_hz < 1.0) {
    throw InputError((root.Has("duration_s") ? root.Child("duration_s") : root).Where() +
                     detail::FormatExact(s.duration_s) + " s at " +
                     detail::FormatExact(s.camera.rate_hz) +
                     " Hz gives no camera frame; duration_s x camera rate_hz must be >= 1");
  }
  try {
    ValidateScenario(s);
  } catch (const InputError& e) {
    throw InputError(root.Where() + e.what());
  }
  return s;
}

Scenario ReadScenario(const std::filesystem::path& file) {
  return ParseScenario(detail::ReadFile(file), file.string(), file.parent_path());
}

}  // namespace doaslam::dataset
