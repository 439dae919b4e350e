// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Rendering checks on tiny inline scenes, and the instance mask.
#include "doaslam/sim/renderer.hpp"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

// a 160 x 120 camera (fovy 60) on a mocap body, `geoms` in the world, one mocap body "thing"
SceneModel TinyScene(const std::string& world, const std::string& thing) {
  SceneModel scene;
  scene.mjcf = R"(<mujoco>
  <option><flag contact="disable"/></option>
  <statistic extent="1" center="0 0 0"/>
  <visual><global offwidth="160" offheight="120"/><quality offsamples="0"/>
    <map znear="0.05" zfar="50"/></visual>
  <worldbody>
    <light directional="true" castshadow="false" dir="0 0 -1"/>
)" + world + R"(
    <body name="eye_body" mocap="true"><camera name="eye" fovy="60"/></body>
    <body name="thing" mocap="true">)" +
               thing + R"(</body>
  </worldbody>
</mujoco>)";
  scene.bodies = {{"thing", 7}};
  return scene;
}

// sphere centre from surface points by linear least squares: |p|^2 = 2 c.p + (r^2 - |c|^2)
Eigen::Vector3d FitSphereCentre(const std::vector<Eigen::Vector3d>& points) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 4);
  Eigen::VectorXd b(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const auto& p = points[static_cast<std::size_t>(i)];
    A.row(i) << 2 * p.x(), 2 * p.y(), 2 * p.z(), 1.0;
    b(i) = p.squaredNorm();
  }
  return A.colPivHouseholderQr().solve(b).head<3>();
}

// back-projects every pixel with instance id `id` into the world through the rendered pose
std::vector<Eigen::Vector3d> WorldPoints(const RenderedFrame& f, const PinholeCamera& K, int id) {
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < f.depth_m.rows; ++v) {
    for (int u = 0; u < f.depth_m.cols; ++u) {
      if (f.instance_ids.at<std::uint16_t>(v, u) != id) continue;
      points.push_back(f.world_from_cam * K.Unproject({u, v}, f.depth_m.at<float>(v, u)));
    }
  }
  return points;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& t,
                       const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  pose.translation() = t;
  return pose;
}

TEST(Renderer, IntrinsicsFollowFovy) {
  Renderer renderer(TinyScene("", R"(<geom type="sphere" size="0.1"/>)"));
  const PinholeCamera& K = renderer.Intrinsics();
  EXPECT_EQ(K.width, 160);
  EXPECT_EQ(K.height, 120);
  EXPECT_NEAR(K.fy, 60.0 / std::tan(std::numbers::pi / 6.0), 1e-9);
  EXPECT_EQ(K.fx, K.fy);
  EXPECT_EQ(K.cx, 79.5);
  EXPECT_EQ(K.cy, 59.5);
}

// A wall perpendicular to the optical axis at 3 m has planar depth 3 m everywhere
TEST(Renderer, PlaneDepthIsExactWithin1mm) {
  Renderer renderer(TinyScene(R"(<geom type="box" pos="0 0 -3.5" size="20 20 0.5"/>)",
                              R"(<geom type="sphere" size="0.01"/>)"));
  // optical z along world -z: camera looking down at a floor whose top face is at z = -3
  renderer.SetCameraPose(Pose({0, 0, 0}, Eigen::Vector3d(1, -1, -1).asDiagonal()));
  renderer.SetBodyPose(0, Pose({50, 50, 50}));
  RenderedFrame frame;
  renderer.Render(&frame);
  double worst = 0.0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u)
      worst = std::max(worst, std::abs(frame.depth_m.at<float>(v, u) - 3.0));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(cv::countNonZero(frame.instance_ids), 0);
}

// A sphere of known centre back-projects onto its centre within 2 mm
TEST(Renderer, SphereCentreBackProjectsWithin2mm) {
  Renderer renderer(TinyScene("", R"(<geom type="sphere" size="0.25"/>)"));
  const Eigen::Isometry3d world_from_cam = Pose({0.2, -0.1, 0.3});
  const Eigen::Vector3d centre = world_from_cam * Eigen::Vector3d(0.35, -0.2, 2.1);
  renderer.SetCameraPose(world_from_cam);
  renderer.SetBodyPose(0, Pose(centre));
  RenderedFrame frame;
  renderer.Render(&frame);
  const auto points = WorldPoints(frame, renderer.Intrinsics(), 7);
  ASSERT_GT(points.size(), 200u);
  EXPECT_LT((FitSphereCentre(points) - centre).norm(), 2e-3);
  EXPECT_TRUE(frame.world_from_cam.isApprox(world_from_cam, 1e-9));
}

// A static ball seen from two poses lands on the same world point; "up" is above
TEST(Renderer, StaticPointAgreesAcrossFramesWithin1cm) {
  Renderer renderer(TinyScene("", R"(<geom type="sphere" size="0.15"/>)"));
  const Eigen::Vector3d ball(1.0, 2.0, 0.8);
  renderer.SetBodyPose(0, Pose(ball));
  // cameras looking along world +y with y_cam = -z_world (upright), the second turned by 20 deg
  Eigen::Matrix3d upright;
  upright << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()) * upright;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& pose : {Pose({1.1, -0.5, 0.5}, upright), Pose({1.9, 0.0, 0.6}, turned)}) {
    renderer.SetCameraPose(pose);
    RenderedFrame frame;
    renderer.Render(&frame);
    const auto points = WorldPoints(frame, renderer.Intrinsics(), 7);
    ASSERT_GT(points.size(), 50u);
    centres.push_back(FitSphereCentre(points));
    // the ball is above both cameras, so it shows in the upper half of the image
    cv::Moments m = cv::moments(frame.instance_ids > 0, true);
    EXPECT_LT(m.m01 / m.m00, 60.0);
  }
  EXPECT_LT((centres[0] - centres[1]).norm(), 1e-2);
  EXPECT_LT((centres[0] - ball).norm(), 1e-2);
}

// Background has depth 0; mask pixels match the projected box
TEST(Renderer, MaskMatchesProjectedBox) {
  Renderer renderer(TinyScene("", R"(<geom type="box" size="0.3 0.2 0.25"/>)"));
  const Eigen::Isometry3d box = Pose(
      {0.1, 0.05, 2.5}, Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1, 0.2).normalized()).matrix());
  renderer.SetCameraPose(Eigen::Isometry3d::Identity());
  renderer.SetBodyPose(0, box);
  RenderedFrame frame;
  renderer.Render(&frame);
  const PinholeCamera& K = renderer.Intrinsics();
  std::vector<cv::Point2f> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c(i & 1 ? 0.3 : -0.3, i & 2 ? 0.2 : -0.2, i & 4 ? 0.25 : -0.25);
    const Eigen::Vector2d uv = K.Project(box * c);
    corners.push_back({static_cast<float>(uv.x()), static_cast<float>(uv.y())});
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  int agree = 0, disagree_inside = 0, total = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const double d = cv::pointPolygonTest(
          hull, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), true);
      const bool masked = frame.instance_ids.at<std::uint16_t>(v, u) == 7;
      EXPECT_EQ(masked, frame.depth_m.at<float>(v, u) > 0.0f) << u << "," << v;
      if (std::abs(d) < 1.0) continue;  // boundary pixels
      ++total;
      if (masked == (d > 0))
        ++agree;
      else
        ++disagree_inside;
    }
  }
  EXPECT_EQ(agree, total) << disagree_inside << " interior pixels disagree";
  EXPECT_GT(cv::countNonZero(frame.instance_ids), 500);
}

// A static wall in front of the left half of the image, body 7 behind it, body 8 behind body 7:
// every pixel's id is the object whose depth it shows (only front faces face the camera: 7's at
// 2.4 m, 8's at 2.9 m, the wall's at 1.49 m), so the wall hides part of 7, and 7 part of 8.
// A static wall 1.5 m ahead covering x < 0, body 7 (a box 0.6 x 0.4 x 0.2 m) and body 8 (0.8 x 0.6 x
// 0.2 m)
SceneModel WallAndTwoBoxes() {
  SceneModel scene = TinyScene(R"(<geom type="box" pos="-0.5 0 1.5" size="0.5 1 0.01"/>)",
                               R"(<geom type="box" size="0.3 0.2 0.1"/>)");
  const std::string second = R"(<body name="other" mocap="true"><geom type="box" size="0.4 0.3 0.1"/>
    </body>
  </worldbody>)";
  scene.mjcf.replace(scene.mjcf.find("</worldbody>"), std::string("</worldbody>").size(), second);
  scene.bodies.push_back({"other", 8});
  return scene;
}

TEST(Renderer, MaskIsWhatTheDepthShows) {
  Renderer renderer(WallAndTwoBoxes());
  renderer.SetCameraPose(Eigen::Isometry3d::Identity());
  renderer.SetBodyPose(0, Pose({0.0, -0.1, 2.5}));
  renderer.SetBodyPose(1, Pose({0.25, 0.1, 3.0}));
  RenderedFrame frame;
  renderer.Render(&frame);
  const PinholeCamera& K = renderer.Intrinsics();
  std::map<int, int> count;
  int wall_over_7 = 0, seven_over_8 = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const double z = frame.depth_m.at<float>(v, u);
      const int id = frame.instance_ids.at<std::uint16_t>(v, u);
      const int expected = std::abs(z - 2.4) < 0.01 ? 7 : std::abs(z - 2.9) < 0.01 ? 8 : 0;
      ASSERT_EQ(id, expected) << "pixel " << u << "," << v << " at depth " << z;
      ++count[id];
      // the ray through the pixel meets 7's front face inside it, or 8's, behind what it shows
      const Eigen::Vector3d ray = K.Unproject({u, v}, 1.0);
      const Eigen::Vector3d on_7 = ray * 2.4, on_8 = ray * 2.9;
      const bool behind_7 = std::abs(on_7.x()) < 0.3 && std::abs(on_7.y() + 0.1) < 0.2;
      const bool behind_8 = std::abs(on_8.x() - 0.25) < 0.4 && std::abs(on_8.y() - 0.1) < 0.3;
      if (behind_7 && std::abs(z - 1.49) < 0.01) ++wall_over_7;
      if (behind_8 && id == 7) ++seven_over_8;
    }
  }
  // areas in the image, from the faces' extents in x/z and y/z times fx·fy: the wall hides x/z < 0,
  // so 7 shows its right half and hides its left; 8 shows what lies right of the wall, outside 7
  const double px2 = K.fx * K.fy;
  const double seven = (0.3 / 2.4) * (0.4 / 2.4) * px2;
  const double seven_on_eight = (0.3 / 2.4) * (0.1 / 2.4 - (-0.2 / 2.9)) * px2;
  const double eight = (0.65 / 2.9) * (0.6 / 2.9) * px2 - seven_on_eight;
  EXPECT_NEAR(count[7], seven, 0.1 * seven);
  EXPECT_NEAR(count[8], eight, 0.1 * eight);
  EXPECT_NEAR(wall_over_7, seven, 0.1 * seven) << "the wall hides the left half of 7";
  EXPECT_NEAR(seven_over_8, seven_on_eight, 0.1 * seven_on_eight) << "7 hides part of 8";
}

// The mask pass reads back only the rectangle the robots' bounding spheres can cover: 8 across the
// image's right border keeps every pixel it shows, and 7 so near that its front face (0.15 m
// away) fills the image is read whole.
TEST(Renderer, MaskHoldsAtTheImageBorderAndUpClose) {
  Renderer renderer(WallAndTwoBoxes());
  const PinholeCamera& K = renderer.Intrinsics();
  renderer.SetCameraPose(Eigen::Isometry3d::Identity());
  renderer.SetBodyPose(0, Pose({0.0, 0.0, -5.0}));  // behind the camera
  // 8's front face spans x/z 0.59 to 0.86; its side face at x = 1.7 m, 2.9 to 3.1 m deep, shows too
  renderer.SetBodyPose(1, Pose({2.1, 0.1, 3.0}));
  RenderedFrame frame;
  renderer.Render(&frame);
  int eight = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const double z = frame.depth_m.at<float>(v, u);
      const bool on_8 = z > 2.89 && z < 3.11;
      ASSERT_EQ(frame.instance_ids.at<std::uint16_t>(v, u), on_8 ? 8 : 0) << u << "," << v;
      eight += std::abs(z - 2.9) < 0.01;
    }
  }
  // the front face from x/z = 1.7/2.9 to the border's (u = W - 1/2), over 8's rows
  const double border = (K.width - 0.5 - K.cx) / K.fx;
  const double expected = (border - 1.7 / 2.9) * (0.6 / 2.9) * K.fx * K.fy;
  EXPECT_NEAR(eight, expected, 0.1 * expected);

  renderer.SetBodyPose(0, Pose({0.0, 0.0, 0.25}));
  renderer.Render(&frame);
  cv::Mat on_7 = (cv::abs(frame.depth_m - 0.15) < 0.001);
  EXPECT_EQ(cv::countNonZero(on_7), K.width * K.height);
  EXPECT_EQ(cv::countNonZero(frame.instance_ids == 7), K.width * K.height);
}

// Both passes read back 3 bytes per pixel and take the rows as packed without padding: the colour
// pass the whole 161-pixel-wide image, the mask pass a rectangle of any width. A box at 16
// distances and three offsets gives read-back widths of every remainder modulo 4 (its bounding
// sphere spans about 40–30 px); a padded row would shift the colours or ids of every row after the
// first against the depth (the background is black and has no depth).
TEST(Renderer, MaskRowsStayInPlaceForEveryReadBackWidth) {
  SceneModel scene = TinyScene("", R"(<geom type="box" size="0.3 0.2 0.1"/>)");
  const std::string size_160 = R"(offwidth="160" offheight="120")";
  scene.mjcf.replace(scene.mjcf.find(size_160), size_160.size(),
                     R"(offwidth="161" offheight="121")");
  Renderer renderer(scene);
  const PinholeCamera& K = renderer.Intrinsics();
  ASSERT_EQ(K.width, 161);
  renderer.SetCameraPose(Eigen::Isometry3d::Identity());
  RenderedFrame frame;
  for (const double x_m : {-0.4, 0.0, 0.35}) {
    for (int k = 0; k < 16; ++k) {
      const double z_m = 2.0 + 0.05 * k;
      renderer.SetBodyPose(0, Pose({x_m, 0.05, z_m}));
      renderer.Render(&frame);
      const cv::Mat shows_box = frame.depth_m > 0.0f;
      const cv::Mat has_id = frame.instance_ids == 7;
      ASSERT_GT(cv::countNonZero(shows_box), 100) << "x " << x_m << " m, z " << z_m << " m";
      EXPECT_EQ(cv::countNonZero(shows_box != has_id), 0) << "x " << x_m << " m, z " << z_m << " m";
      EXPECT_EQ(cv::countNonZero((frame.instance_ids != 0) & (frame.instance_ids != 7)), 0);
      cv::Mat gray;
      cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
      EXPECT_EQ(cv::countNonZero((gray > 0) != shows_box), 0) << "the colour pass's rows";
    }
  }
}

TEST(Renderer, BadSceneIsAnInputError) {
  SceneModel scene = TinyScene("<geom type=\"nosuch\"/>", "");
  ExpectErrorContaining<InputError>([&] { Renderer{scene}; }, {"MJCF scene: ", "nosuch"});
  scene = TinyScene("", "<geom type=\"sphere\" size=\"0.1\"/>");
  scene.camera = "missing";
  ExpectErrorContaining<InputError>([&] { Renderer{scene}; }, {"scene has no camera 'missing'"});
  // more textures than MuJoCo 2.2.2's rendering context holds (kMaxSceneTextures)
  std::string textures;
  for (int i = 0; i < 101; ++i) {
    textures += "<texture name=\"t" + std::to_string(i) +
                "\" type=\"2d\" builtin=\"flat\" width=\"8\" height=\"8\"/>";
  }
  scene = TinyScene("", "<geom type=\"sphere\" size=\"0.1\"/>");
  scene.mjcf.replace(scene.mjcf.find("<worldbody>"), 0, "<asset>" + textures + "</asset>\n");
  ExpectErrorContaining<InputError>(
      [&] { Renderer{scene}; },
      {"MJCF scene: 101 textures; MuJoCo 2.2.2's renderer holds at most 100"});
  // more geoms than the visual scene holds: MuJoCo would leave the last ones out of the image
  std::string geoms;
  for (int i = 0; i < 2001; ++i) {
    geoms += "<geom type=\"sphere\" size=\"0.01\" pos=\"0 0 " + std::to_string(-1.0 - i) + "\"/>";
  }
  scene = TinyScene(geoms, "");
  ExpectErrorContaining<InputError>([&] { Renderer{scene}; },
                                    {"MJCF scene: 2001 geoms; the renderer draws at most 2000"});
}

}  // namespace
}  // namespace doaslam::sim
