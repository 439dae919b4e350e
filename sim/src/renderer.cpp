// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/renderer.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

// MuJoCo reports fatal errors through a callback that would otherwise exit the process
[[noreturn]] void ThrowMujocoError(const char* msg) { throw Error(std::string("MuJoCo: ") + msg); }

void InstallErrorHandler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_error = ThrowMujocoError; });
}

struct OsMesaDeleter {
  void operator()(OSMesaContext ctx) const { OSMesaDestroyContext(ctx); }
};
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The image rectangle that a sphere (centre p_in_cam, radius_m) can cover: the range of X/Z and Y/Z
// over its bounding box, a pixel more on each side; the whole image when the sphere reaches the
// near plane or has no bound (radius 0: MuJoCo's planes).
cv::Rect SphereImageBounds(const Eigen::Vector3d& p_in_cam, double radius_m,
                           const PinholeCamera& K, double near_m) {
  const cv::Rect image(0, 0, K.width, K.height);
  const double z_near = p_in_cam.z() - radius_m, z_far = p_in_cam.z() + radius_m;
  if (radius_m <= 0.0 || z_near <= near_m) return image;
  // X/Z over X in [c - r, c + r], Z in [z_near, z_far]: the smallest at the smallest X, divided by
  // the nearest Z when X < 0 and by the farthest otherwise; the largest the other way round
  const auto pixel_range = [&](double c, double f, double principal, double limit) {
    const double lo = c - radius_m, hi = c + radius_m;
    const double first = principal + f * lo / (lo < 0 ? z_near : z_far) - 1.0;
    const double last = principal + f * hi / (hi > 0 ? z_near : z_far) + 1.0;
    return std::pair{static_cast<int>(std::floor(std::clamp(first, -1.0, limit))),
                     static_cast<int>(std::ceil(std::clamp(last, -1.0, limit)))};
  };
  const auto [u0, u1] = pixel_range(p_in_cam.x(), K.fx, K.cx, K.width);
  const auto [v0, v1] = pixel_range(p_in_cam.y(), K.fy, K.cy, K.height);
  return cv::Rect(cv::Point(u0, v0), cv::Point(u1 + 1, v1 + 1)) & image;
}

// camera axes: optical (x right, y down, z forward) = MuJoCo (x right, y up, -z forward)
// diag(1,-1,-1)
const Eigen::Matrix3d kFlipYz = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();

// geoms the visual scene holds: mjv_updateScene leaves out those beyond it (mjWARN_VGEOMFULL)
constexpr int kMaxSceneGeoms = 2000;

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<std::remove_pointer_t<OSMesaContext>, OsMesaDeleter> gl;
  std::vector<unsigned char> gl_buffer = std::vector<unsigned char>(64 * 64 * 4);
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  bool scene_made = false, context_made = false;
  mjrRect viewport{0, 0, 0, 0};
  int camera_id = -1;
  PinholeCamera intrinsics;
  std::vector<int> mocap_of_body;       // SceneModel::bodies index -> mocap id
  std::vector<int> instance_of_body;    // MuJoCo body id -> instance id
  std::vector<unsigned char> rgb, seg;  // bottom-up readback buffers
  std::vector<float> depth, seg_depth;

  ~Impl() {
    if (gl) OSMesaMakeCurrent(gl.get(), gl_buffer.data(), GL_UNSIGNED_BYTE, 64, 64);
    if (context_made) mjr_freeContext(&context);
    if (scene_made) mjv_freeScene(&scene);
  }

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(gl.get(), gl_buffer.data(), GL_UNSIGNED_BYTE, 64, 64)) {
      throw Error("OSMesaMakeCurrent failed");
    }
  }

  void UploadTextures(const SceneModel& s) {
    mjModel* m = model.get();
    for (const auto& t : s.textures) {
      const int id = mj_name2id(m, mjOBJ_TEXTURE, t.name.c_str());
      if (id < 0) throw InputError("scene has no texture '" + t.name + "'");
      const int w = m->tex_width[id], h = m->tex_height[id];
      cv::Mat sized;
      cv::resize(t.rgb, sized, cv::Size(w, h), 0, 0, cv::INTER_AREA);
      DOASLAM_ASSERT(sized.isContinuous() && sized.type() == CV_8UC3, "texture must be RGB8");
      std::memcpy(m->tex_rgb + m->tex_adr[id], sized.data, static_cast<std::size_t>(w * h * 3));
    }
  }
};

Renderer::Renderer(const SceneModel& s) : impl_(std::make_unique<Impl>()) {
  InstallErrorHandler();
  Impl& r = *impl_;
  // 1. GL context first (ALGORITHMS.md §7.8)
  r.gl.reset(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr));
  if (!r.gl) throw Error("OSMesaCreateContextExt failed: no offscreen GL context");
  r.MakeCurrent();
  // 2. model from an in-memory file, and state
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(s.mjcf.size());
  if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", size) != 0) throw Error("mjVFS is full");
  const int file = mj_findFileVFS(vfs.get(), "scene.xml");
  std::memcpy(vfs->filedata[file], s.mjcf.data(), s.mjcf.size());
  char error[1000] = "";
  r.model.reset(mj_loadXML("scene.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!r.model) throw InputError(std::string("MJCF scene: ") + error);
  mjModel* m = r.model.get();
  if (static_cast<std::size_t>(m->ntex) > kMaxSceneTextures) {
    throw InputError("MJCF scene: " + std::to_string(m->ntex) +
                     " textures; MuJoCo 2.2.2's renderer holds at most " +
                     std::to_string(kMaxSceneTextures));
  }
  if (m->ngeom > kMaxSceneGeoms) {
    throw InputError("MJCF scene: " + std::to_string(m->ngeom) +
                     " geoms; the renderer draws at most " + std::to_string(kMaxSceneGeoms));
  }
  r.data.reset(mj_makeData(m));
  r.UploadTextures(s);
  // bodies and camera
  r.instance_of_body.assign(static_cast<std::size_t>(m->nbody), 0);
  for (const auto& body : s.bodies) {
    const int id = mj_name2id(m, mjOBJ_BODY, body.name.c_str());
    if (id < 0 || m->body_mocapid[id] < 0) {
      throw InputError("scene has no mocap body '" + body.name + "'");
    }
    r.mocap_of_body.push_back(m->body_mocapid[id]);
    r.instance_of_body[static_cast<std::size_t>(id)] = body.instance_id;
  }
  r.camera_id = mj_name2id(m, mjOBJ_CAMERA, s.camera.c_str());
  if (r.camera_id < 0) throw InputError("scene has no camera '" + s.camera + "'");
  // 3. visualisation objects and the offscreen buffer
  mjv_defaultScene(&r.scene);
  mjv_defaultCamera(&r.camera);
  mjv_defaultOption(&r.option);
  mjr_defaultContext(&r.context);
  mjv_makeScene(m, &r.scene, kMaxSceneGeoms);
  r.scene_made = true;
  mjr_makeContext(m, &r.context, mjFONTSCALE_100);
  r.context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) throw Error("no MuJoCo offscreen buffer");
  // 4.-6. viewport, fixed camera, throughput flags
  r.viewport = mjr_maxViewport(&r.context);
  r.camera.type = mjCAMERA_FIXED;
  r.camera.fixedcamid = r.camera_id;
  r.scene.flags[mjRND_SHADOW] = 0;
  r.scene.flags[mjRND_REFLECTION] = 0;
  r.scene.flags[mjRND_SKYBOX] = 0;
  const int W = r.viewport.width, H = r.viewport.height;
  const double fy = 0.5 * H / std::tan(0.5 * m->cam_fovy[r.camera_id] * std::numbers::pi / 180.0);
  r.intrinsics = {
      .width = W, .height = H, .fx = fy, .fy = fy, .cx = 0.5 * (W - 1), .cy = 0.5 * (H - 1)};
  r.rgb.resize(static_cast<std::size_t>(W * H * 3));
  r.seg.resize(r.rgb.size());
  r.depth.resize(static_cast<std::size_t>(W * H));
  r.seg_depth.resize(r.depth.size());
}

Renderer::~Renderer() = default;

const PinholeCamera& Renderer::Intrinsics() const { return impl_->intrinsics; }

void Renderer::SetBodyPose(std::size_t index, const Eigen::Isometry3d& world_from_body) {
  DOASLAM_ASSERT(index < impl_->mocap_of_body.size(), "body index out of range");
  mjData* d = impl_->data.get();
  const int k = impl_->mocap_of_body[index];
  const Eigen::Quaterniond q(world_from_body.linear());
  const Eigen::Vector3d t = world_from_body.translation();
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * k + i] = t[i];
  d->mocap_quat[4 * k + 0] = q.w();
  d->mocap_quat[4 * k + 1] = q.x();
  d->mocap_quat[4 * k + 2] = q.y();
  d->mocap_quat[4 * k + 3] = q.z();
}

void Renderer::SetCameraPose(const Eigen::Isometry3d& world_from_cam) {
  const mjModel* m = impl_->model.get();
  const int body = m->cam_bodyid[impl_->camera_id];
  const int k = m->body_mocapid[body];
  if (k < 0) throw InputError("SetCameraPose: the camera's body is not a mocap body");
  Eigen::Isometry3d world_from_mj = world_from_cam;
  world_from_mj.linear() = world_from_cam.linear() * kFlipYz;
  mjData* d = impl_->data.get();
  const Eigen::Quaterniond q(world_from_mj.linear());
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * k + i] = world_from_mj.translation()[i];
  d->mocap_quat[4 * k + 0] = q.w();
  d->mocap_quat[4 * k + 1] = q.x();
  d->mocap_quat[4 * k + 2] = q.y();
  d->mocap_quat[4 * k + 3] = q.z();
}

void Renderer::Render(RenderedFrame* frame, bool with_mask) {
  Impl& r = *impl_;
  const mjModel* m = r.model.get();
  mjData* d = r.data.get();
  r.MakeCurrent();
  // 7. kinematics of the mocap state, scene update, colour and depth pass
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
  mjv_updateScene(m, d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  r.scene.flags[mjRND_SEGMENT] = 0;
  r.scene.flags[mjRND_IDCOLOR] = 0;
  mjr_render(r.viewport, &r.scene, &r.context);
  mjr_readPixels(r.rgb.data(), r.depth.data(), r.viewport, &r.context);
  const int W = r.viewport.width, H = r.viewport.height;
  // depth buffer to planar metric depth (ALGORITHMS.md §7.8)
  const double n = m->vis.map.znear * m->stat.extent, f = m->vis.map.zfar * m->stat.extent;
  frame->bgr.create(H, W, CV_8UC3);
  frame->depth_m.create(H, W, CV_32FC1);
  for (int row = 0; row < H; ++row) {
    const auto src = static_cast<std::size_t>((H - 1 - row) * W);
    auto* bgr = frame->bgr.ptr<cv::Vec3b>(row);
    auto* z = frame->depth_m.ptr<float>(row);
    for (int col = 0; col < W; ++col) {
      const std::size_t i = src + static_cast<std::size_t>(col);
      bgr[col] = {r.rgb[3 * i + 2], r.rgb[3 * i + 1], r.rgb[3 * i]};
      const double buffer = r.depth[i];
      z[col] = buffer >= 1.0 ? 0.0f : static_cast<float>(n / (1.0 - buffer * (1.0 - n / f)));
    }
  }
  // the pose actually rendered (ALGORITHMS.md §7.8)
  Eigen::Matrix3d R_mj;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R_mj(i, j) = d->cam_xmat[9 * r.camera_id + 3 * i + j];
  }
  frame->world_from_cam.linear() = R_mj * kFlipYz;
  frame->world_from_cam.translation() =
      Eigen::Vector3d(d->cam_xpos[3 * r.camera_id], d->cam_xpos[3 * r.camera_id + 1],
                      d->cam_xpos[3 * r.camera_id + 2]);
  if (!with_mask) return;
  // instance-mask pass (ALGORITHMS.md §7.8): the instance bodies' geoms alone, in segmentation
  // colours (segid + 1, segid indexing the scene's geoms); a pixel is theirs only where this depth
  // is the colour pass's, so a static geom in front still hides them. Drawing the room again
  // would cost most of the pass; reading back only the rectangle their bounding spheres can cover
  // saves most of the rest.
  const int scene_geoms = r.scene.ngeom;
  std::vector<std::uint16_t> instance_of_segid(static_cast<std::size_t>(scene_geoms) + 1, 0);
  const Eigen::Isometry3d cam_from_world = frame->world_from_cam.inverse();
  cv::Rect covered;
  int kept = 0;
  for (int g = 0; g < scene_geoms; ++g) {
    const mjvGeom& geom = r.scene.geoms[g];
    if (geom.objtype != mjOBJ_GEOM || geom.segid < 0 || geom.segid >= scene_geoms) continue;
    const int instance = r.instance_of_body[static_cast<std::size_t>(m->geom_bodyid[geom.objid])];
    if (instance == 0) continue;
    instance_of_segid[static_cast<std::size_t>(geom.segid) + 1] =
        static_cast<std::uint16_t>(instance);
    const Eigen::Vector3d p_in_world(geom.pos[0], geom.pos[1], geom.pos[2]);
    covered |= SphereImageBounds(cam_from_world * p_in_world, m->geom_rbound[geom.objid],
                                 r.intrinsics, n);
    r.scene.geoms[kept++] = geom;
  }
  r.scene.ngeom = kept;  // the next Render's mjv_updateScene rebuilds the list
  frame->instance_ids.create(H, W, CV_16UC1);
  frame->instance_ids.setTo(0);
  if (covered.empty()) return;
  r.scene.flags[mjRND_SEGMENT] = 1;
  r.scene.flags[mjRND_IDCOLOR] = 1;
  mjr_render(r.viewport, &r.scene, &r.context);
  // OpenGL's rectangle counts rows from the bottom
  const mjrRect readback{covered.x, H - covered.y - covered.height, covered.width, covered.height};
  mjr_readPixels(r.seg.data(), r.seg_depth.data(), readback, &r.context);
  for (int row = covered.y; row < covered.y + covered.height; ++row) {
    const int from_bottom = covered.y + covered.height - 1 - row;
    const auto seg_row = static_cast<std::size_t>(from_bottom * covered.width);
    const auto depth_row = static_cast<std::size_t>((H - 1 - row) * W + covered.x);
    auto* ids = frame->instance_ids.ptr<std::uint16_t>(row) + covered.x;
    for (int col = 0; col < covered.width; ++col) {
      const std::size_t i = seg_row + static_cast<std::size_t>(col);
      const std::size_t code = r.seg[3 * i] + (std::size_t{r.seg[3 * i + 1]} << 8) +
                               (std::size_t{r.seg[3 * i + 2]} << 16);
      const bool in_front = r.seg_depth[i] <= r.depth[depth_row + static_cast<std::size_t>(col)];
      ids[col] = in_front && code < instance_of_segid.size() ? instance_of_segid[code] : 0;
    }
  }
}

}  // namespace doaslam::sim
