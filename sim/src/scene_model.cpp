// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/scene_model.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "doaslam/error.hpp"
#include "doaslam/sim/procedural_texture.hpp"

namespace doaslam::sim {

namespace {

using dataset::ClutterKind;
using dataset::RobotModel;

constexpr int kPlaneTexture = 512;  // pixels per side of wall, floor and poster textures
constexpr int kCubeTexture = 128;   // pixels per face of box, pillar and robot textures

std::string F(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

std::string V(const Eigen::Vector3d& v) { return F(v.x()) + " " + F(v.y()) + " " + F(v.z()); }

std::uint64_t Mix(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t x = seed * 0x9e3779b97f4a7c15ULL + salt * 0xbf58476d1ce4e5b9ULL + 1;
  x = (x ^ (x >> 31)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 29);
}

class Builder {
 public:
  // without images the model's textures are named and counted but left empty
  Builder(const dataset::Scenario& s, bool images) : s_(s), images_(images) {}

  // a texture and material pair; planes repeat every tile_m (texuniform), cubes wrap the geom
  std::string Material(const std::string& name, const dataset::SurfaceLook& look, bool cube,
                       double repeat_x = 1.0, double repeat_y = 1.0, bool per_metre = true) {
    const int size = cube ? kCubeTexture : kPlaneTexture;
    assets_ += "    <texture name=\"t_" + name + "\" type=\"" + (cube ? "cube" : "2d") +
               "\" builtin=\"flat\" width=\"" + std::to_string(size) + "\" height=\"" +
               std::to_string(size) + "\" rgb1=\"1 1 1\"/>\n";
    assets_ += "    <material name=\"m_" + name + "\" texture=\"t_" + name + "\" texrepeat=\"" +
               F(repeat_x) + " " + F(repeat_y) + "\"" +
               (cube || !per_metre ? "" : " texuniform=\"true\"") +
               " specular=\"0.1\" shininess=\"0.1\"/>\n";
    const int height = cube ? 6 * size : size;
    const std::uint64_t seed = Mix(s_.seed, ++salt_);
    model_.textures.push_back(
        {"t_" + name, images_ ? ProceduralTexture(look, size, height, seed) : cv::Mat()});
    return "m_" + name;
  }

  std::string Plane(const std::string& name, const Eigen::Vector3d& pos,
                    const Eigen::Vector3d& axis, double angle_deg, double half_x, double half_y,
                    const std::string& material) {
    return "    <geom name=\"" + name + "\" type=\"plane\" pos=\"" + V(pos) + "\" axisangle=\"" +
           V(axis) + " " + F(angle_deg) + "\" size=\"" + F(half_x) + " " + F(half_y) +
           " 0.5\" material=\"" + material + "\"/>\n";
  }

  void Room() {
    const Eigen::Vector3d L = s_.room.size_m;
    const auto& r = s_.room;
    const std::string floor =
        Material("floor", r.floor, false, 1.0 / r.floor.tile_m, 1.0 / r.floor.tile_m);
    const std::string ceiling =
        Material("ceiling", r.ceiling, false, 1.0 / r.ceiling.tile_m, 1.0 / r.ceiling.tile_m);
    const std::string walls =
        Material("walls", r.walls, false, 1.0 / r.walls.tile_m, 1.0 / r.walls.tile_m);
    // planes face into the room: their local +z is the inward normal
    world_ += Plane("floor", {L.x() / 2, L.y() / 2, 0}, {1, 0, 0}, 0, L.x() / 2, L.y() / 2, floor);
    world_ += Plane("ceiling", {L.x() / 2, L.y() / 2, L.z()}, {1, 0, 0}, 180, L.x() / 2, L.y() / 2,
                    ceiling);
    world_ +=
        Plane("wall_x0", {0, L.y() / 2, L.z() / 2}, {0, 1, 0}, 90, L.z() / 2, L.y() / 2, walls);
    world_ += Plane("wall_x1", {L.x(), L.y() / 2, L.z() / 2}, {0, 1, 0}, -90, L.z() / 2, L.y() / 2,
                    walls);
    world_ +=
        Plane("wall_y0", {L.x() / 2, 0, L.z() / 2}, {1, 0, 0}, -90, L.x() / 2, L.z() / 2, walls);
    world_ +=
        Plane("wall_y1", {L.x() / 2, L.y(), L.z() / 2}, {1, 0, 0}, 90, L.x() / 2, L.z() / 2, walls);
  }

  void Clutter() {
    const Eigen::Vector3d L = s_.room.size_m;
    for (std::size_t i = 0; i < s_.clutter.size(); ++i) {
      const auto& c = s_.clutter[i];
      const std::string name = "clutter" + std::to_string(i);
      if (c.kind == ClutterKind::kPoster) {
        // 2 mm in front of its wall, facing into the room, stretched once over the poster
        const std::string m = Material(name, c.look, false, 1.0, 1.0, false);
        const double u = c.position_m.x(), z = c.position_m.y(), d = 0.002;
        const double hw = c.size_m.x() / 2, hh = c.size_m.z() / 2;
        if (c.wall == "x=0") world_ += Plane(name, {d, u, z}, {0, 1, 0}, 90, hh, hw, m);
        if (c.wall == "x=Lx") world_ += Plane(name, {L.x() - d, u, z}, {0, 1, 0}, -90, hh, hw, m);
        if (c.wall == "y=0") world_ += Plane(name, {u, d, z}, {1, 0, 0}, -90, hw, hh, m);
        if (c.wall == "y=Ly") world_ += Plane(name, {u, L.y() - d, z}, {1, 0, 0}, 90, hw, hh, m);
        continue;
      }
      const std::string m = Material(name, c.look, true);
      const Eigen::Vector3d pos(c.position_m.x(), c.position_m.y(), c.size_m.z() / 2);
      if (c.kind == ClutterKind::kBox) {
        world_ += "    <geom name=\"" + name + "\" type=\"box\" pos=\"" + V(pos) +
                  "\" euler=\"0 0 " + F(c.yaw_deg) + "\" size=\"" + V(c.size_m / 2) +
                  "\" material=\"" + m + "\"/>\n";
      } else if (c.kind == ClutterKind::kShelf) {
        world_ += "    <body name=\"" + name + "\" pos=\"" + V(pos) + "\" euler=\"0 0 " +
                  F(c.yaw_deg) + "\">\n" + Shelf(m, c.size_m) + "    </body>\n";
      } else {
        world_ += "    <geom name=\"" + name + "\" type=\"cylinder\" pos=\"" + V(pos) +
                  "\" size=\"" + F(c.size_m.x() / 2) + " " + F(c.size_m.z() / 2) +
                  "\" material=\"" + m + "\"/>\n";
      }
    }
  }

  static std::string Box(const std::string& m, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& size) {
    return "      <geom type=\"box\" pos=\"" + V(centre) + "\" size=\"" + V(size / 2) +
           "\" material=\"" + m + "\"/>\n";
  }

  // side panels, a back and four boards inside the bounding box, open towards +x
  static std::string Shelf(const std::string& m, const Eigen::Vector3d& S) {
    constexpr double t = 0.02;
    std::string geoms;
    geoms += Box(m, {0, S.y() / 2 - t / 2, 0}, {S.x(), t, S.z()});
    geoms += Box(m, {0, -S.y() / 2 + t / 2, 0}, {S.x(), t, S.z()});
    geoms += Box(m, {-S.x() / 2 + t / 2, 0, 0}, {t, S.y() - 2 * t, S.z()});
    for (int k = 0; k < 4; ++k) {
      const double z = -S.z() / 2 + t / 2 + k * (S.z() - t) / 3.0;
      geoms += Box(m, {t / 2, 0, z}, {S.x() - t, S.y() - 2 * t, t});
    }
    return geoms;
  }

  // robot bodies fill their bounding box: body frame at its centre, x forward, z up
  void Robots() {
    for (std::size_t i = 0; i < s_.robots.size(); ++i) {
      const auto& r = s_.robots[i];
      const std::string name = "robot" + std::to_string(i + 1);
      const std::string m = Material(name, r.look, true);
      const Eigen::Vector3d S = r.size_m;
      const double bottom = -S.z() / 2;
      std::string geoms;
      switch (r.model) {
        case RobotModel::kSparkT: {
          dataset::SurfaceLook track{.rgb = {0.12, 0.12, 0.12},
                                     .texture = dataset::TextureKind::kNoise};
          const std::string mt = Material(name + "_track", track, true);
          geoms +=
              Box(mt, {0, 0.4 * S.y(), bottom + 0.15 * S.z()}, {S.x(), 0.2 * S.y(), 0.3 * S.z()});
          geoms +=
              Box(mt, {0, -0.4 * S.y(), bottom + 0.15 * S.z()}, {S.x(), 0.2 * S.y(), 0.3 * S.z()});
          geoms += Box(m, {0, 0, bottom + 0.3 * S.z()}, {0.95 * S.x(), 0.6 * S.y(), 0.5 * S.z()});
          geoms += Box(m, {-0.1 * S.x(), 0, bottom + 0.775 * S.z()},
                       {0.6 * S.x(), 0.7 * S.y(), 0.45 * S.z()});
          break;
        }
        case RobotModel::kAgv: {
          dataset::SurfaceLook deck{.rgb = {0.8, 0.75, 0.2},
                                    .texture = dataset::TextureKind::kChecker};
          const std::string md = Material(name + "_deck", deck, true);
          geoms += Box(m, {0, 0, bottom + 0.35 * S.z()}, {S.x(), S.y(), 0.7 * S.z()});
          geoms += Box(md, {0, 0, bottom + 0.85 * S.z()}, {0.9 * S.x(), 0.9 * S.y(), 0.3 * S.z()});
          break;
        }
        case RobotModel::kBox: geoms += Box(m, {0, 0, 0}, S); break;
        case RobotModel::kCylinder:
          geoms += "      <geom type=\"cylinder\" size=\"" + F(0.5 * std::min(S.x(), S.y())) + " " +
                   F(S.z() / 2) + "\" material=\"" + m + "\"/>\n";
          break;
      }
      world_ += "    <body name=\"" + name + "\" mocap=\"true\" pos=\"0 0 " +
                F(-10.0 - static_cast<double>(i)) + "\">\n" + geoms + "    </body>\n";
      model_.bodies.push_back({name, static_cast<int>(i + 1)});
    }
  }

  SceneModel Finish() {
    const Eigen::Vector3d L = s_.room.size_m;
    const auto& cam = s_.camera;
    std::string& x = model_.mjcf;
    x = "<mujoco model=\"" + s_.name + "\">\n";
    x += "  <compiler angle=\"degree\"/>\n";
    x += "  <option><flag contact=\"disable\" gravity=\"disable\"/></option>\n";
    x += "  <default><geom contype=\"0\" conaffinity=\"0\"/></default>\n";
    x += "  <statistic extent=\"1\" center=\"" + V(L / 2) + "\"/>\n";
    x += "  <visual>\n    <global offwidth=\"" + std::to_string(cam.width) + "\" offheight=\"" +
         std::to_string(cam.height) + "\" fovy=\"" + F(cam.fovy_deg) + "\"/>\n";
    x += "    <quality offsamples=\"0\" shadowsize=\"1024\"/>\n";
    x += "    <map znear=\"0.05\" zfar=\"50\"/>\n";
    x += "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.25 0.25 0.25\" "
         "specular=\"0 0 0\"/>\n  </visual>\n";
    x += "  <asset>\n" + assets_ + "  </asset>\n";
    x += "  <worldbody>\n";
    x += "    <light directional=\"true\" castshadow=\"false\" diffuse=\"0.35 0.35 0.35\" "
         "specular=\"0 0 0\" pos=\"" +
         V(L / 2) + "\" dir=\"0.3 0.2 -1\"/>\n";
    x += "    <light castshadow=\"false\" diffuse=\"0.25 0.25 0.25\" specular=\"0 0 0\" pos=\"" +
         V({L.x() * 0.25, L.y() * 0.3, L.z() - 0.1}) + "\" dir=\"0 0 -1\" cutoff=\"80\"/>\n";
    x += world_;
    x += "    <body name=\"eye_body\" mocap=\"true\" pos=\"" + V(L / 2) +
         "\">\n      <camera name=\"eye\" fovy=\"" + F(cam.fovy_deg) + "\"/>\n    </body>\n";
    x += "  </worldbody>\n</mujoco>\n";
    return std::move(model_);
  }

 private:
  const dataset::Scenario& s_;
  const bool images_;
  SceneModel model_;
  std::string assets_, world_;
  std::uint64_t salt_ = 0;
};

SceneModel Build(const dataset::Scenario& scenario, bool images) {
  Builder b(scenario, images);
  b.Room();
  b.Clutter();
  b.Robots();
  return b.Finish();
}

}  // namespace

SceneModel BuildSceneModel(const dataset::Scenario& scenario) { return Build(scenario, true); }

void CheckSceneTextures(const dataset::Scenario& scenario) {
  const std::size_t count = Build(scenario, false).textures.size();
  if (count > kMaxSceneTextures) {
    throw InputError(scenario.source_name + ": the scene needs " + std::to_string(count) +
                     " textures (3 for the room, 1 per clutter item and per box or cylinder "
                     "robot, 2 per spark-t or agv); MuJoCo 2.2.2's renderer holds at most " +
                     std::to_string(kMaxSceneTextures) + ": use fewer robots or clutter items");
  }
}

}  // namespace doaslam::sim
