// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Fast image-source loop (ALGORITHMS.md §7.2, fast implementation): the image enumeration is
// shared by all microphones, the Hann-windowed sinc comes from a table with linear interpolation,
// and the images are split over std::thread workers that each accumulate into their own buffer.
#include "doaslam/sim/rir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>
#include <thread>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "windowed_sinc.hpp"

namespace doaslam::sim {

namespace {

using detail::WindowedSincTable;

// One reflected or translated copy of the source along one axis, in samples.
struct AxisImage {
  double coord;  // (1 − 2q)·s̃ + 2m·L̃
  double refl;   // β_a1^|m − q| · β_a2^|m|
  int order;     // |2m − q|
};

// Per-axis images of the Habets loop, m ∈ [−n, n], q ∈ {0, 1}; axes above max_order are dropped.
std::vector<AxisImage> AxisImages(double s, double L, double beta1, double beta2, int n,
                                  int max_order) {
  std::vector<AxisImage> images;
  for (int m = -n; m <= n; ++m) {
    for (int q = 0; q <= 1; ++q) {
      const int order = std::abs(2 * m - q);
      if (max_order >= 0 && order > max_order) continue;
      images.push_back({(1 - 2 * q) * s + 2.0 * m * L,
                        std::pow(beta1, std::abs(m - q)) * std::pow(beta2, std::abs(m)), order});
    }
  }
  return images;
}

struct LoopContext {
  const RirOptions* options;
  int num_samples;
  const WindowedSincTable* sinc;
  Eigen::Matrix3Xd mics;  // in samples
  Eigen::Vector3d centre;
  double radius;
  Eigen::Vector3d look;
  double rho;
  double gain_scale;  // 1 / (4π·c·Ts)
};

// h[n] += g0·t0[n] + g1·t1[n] for n < count: one arrival spread by two linearly interpolated
// windowed-sinc table rows.
inline void AddTaps(float* __restrict h, const float* __restrict t0, const float* __restrict t1,
                    float g0, float g1, int count) {
  for (int n = 0; n < count; ++n) h[n] += g0 * t0[n] + g1 * t1[n];
}

// Arrival of one image at every microphone m < count (a multiple of the vector width; padding
// microphones lie beyond the RIR): distance d_m (samples), ⌊d_m⌋ clamped to `limit`, the table row
// p_m = ⌊(1 − frac)·P⌋ and the gains g·(1 − w) and g·w of rows p_m and p_m + 1, where
// g = scale·D_m/d_m with the receiver pattern D_m = ρ + (1 − ρ)·(u·R)/|R| (ALGORITHMS.md §7.2), and
// u·R = look_image − look_mic[m]. One loop the compiler vectorises, kept out of line because it
// does not vectorise once inlined into the image loop.
__attribute__((noinline)) void Arrivals(
    const double* __restrict mic_x, const double* __restrict mic_y, const double* __restrict mic_z,
    const double* __restrict look_mic, double x, double y, double z, double look_image,
    double scale, double rho, double limit, double points, std::size_t count,
    double* __restrict dist, int* __restrict whole, int* __restrict row, float* __restrict g0,
    float* __restrict g1) {
  for (std::size_t m = 0; m < count; ++m) {
    const double Rx = x - mic_x[m], Ry = y - mic_y[m], Rz = z - mic_z[m];
    const double d = std::sqrt(Rx * Rx + Ry * Ry + Rz * Rz);
    const double inv_d = 1.0 / d;
    const double clamped = d < limit ? d : limit;
    const int k = static_cast<int>(clamped);  // ⌊d⌋, as d ≥ 0
    const double pos = (1.0 - (clamped - k)) * points;
    const int p = static_cast<int>(pos);
    const double w = pos - p;
    const double g = scale * inv_d * (rho + (1.0 - rho) * (look_image - look_mic[m]) * inv_d);
    dist[m] = d;
    whole[m] = k;
    row[m] = p;
    g0[m] = static_cast<float>(g * (1.0 - w));
    g1[m] = static_cast<float>(g * w);
  }
}

// Adds the arrivals of every image whose x part has index ≡ worker (mod num_workers).
void AccumulateImages(const LoopContext& ctx, const std::vector<AxisImage>& xs,
                      const std::vector<AxisImage>& ys, const std::vector<AxisImage>& zs,
                      int worker, int num_workers, std::vector<float>& out) {
  const int N = ctx.num_samples;
  const int M = static_cast<int>(ctx.mics.cols());
  const int taps = ctx.sinc->Taps();
  const int half = taps / 2;
  const double points = ctx.sinc->PointsPerSample();
  const double reach = N + ctx.radius;
  // microphone coordinates as separate arrays padded to a multiple of 8 with microphones far
  // beyond the RIR, and u·r_m for the pattern's u·R = u·image − u·r_m
  constexpr std::size_t kWidth = 8;
  const auto size = (static_cast<std::size_t>(M) + kWidth - 1) / kWidth * kWidth;
  constexpr double kFar = 1e12;
  std::vector<double> mic_x(size, kFar), mic_y(size, kFar), mic_z(size, kFar), look_mic(size);
  std::vector<double> dist(size);
  std::vector<int> whole(size), row(size);
  std::vector<float> g0(size), g1(size);
  for (std::size_t m = 0; m < static_cast<std::size_t>(M); ++m) {
    mic_x[m] = ctx.mics(0, static_cast<Eigen::Index>(m));
    mic_y[m] = ctx.mics(1, static_cast<Eigen::Index>(m));
    mic_z[m] = ctx.mics(2, static_cast<Eigen::Index>(m));
    look_mic[m] = ctx.look.dot(ctx.mics.col(static_cast<Eigen::Index>(m)));
  }
  for (std::size_t ix = static_cast<std::size_t>(worker); ix < xs.size();
       ix += static_cast<std::size_t>(num_workers)) {
    const AxisImage& ax = xs[ix];
    const double dx = ax.coord - ctx.centre.x();
    if (std::abs(dx) >= reach) continue;
    for (const AxisImage& ay : ys) {
      const double dy = ay.coord - ctx.centre.y();
      const double dxy2 = dx * dx + dy * dy;
      if (dxy2 >= reach * reach) continue;
      for (const AxisImage& az : zs) {
        const int order = ax.order + ay.order + az.order;
        if (order < ctx.options->min_order) continue;
        if (ctx.options->max_order >= 0 && order > ctx.options->max_order) continue;
        const double dz = az.coord - ctx.centre.z();
        if (dxy2 + dz * dz >= reach * reach) continue;
        const double refl_scale = ax.refl * ay.refl * az.refl * ctx.gain_scale;
        // arrival of every microphone first, then the taps n = 0..T_w−1 at ⌊d⌋ − T_w/2 + 1 + n
        const double look_image =
            ctx.look.x() * ax.coord + ctx.look.y() * ay.coord + ctx.look.z() * az.coord;
        Arrivals(mic_x.data(), mic_y.data(), mic_z.data(), look_mic.data(), ax.coord, ay.coord,
                 az.coord, look_image, refl_scale, ctx.rho, N, points, size, dist.data(),
                 whole.data(), row.data(), g0.data(), g1.data());
        for (std::size_t m = 0; m < static_cast<std::size_t>(M); ++m) {
          if (dist[m] >= N) continue;
          const int start = whole[m] - half + 1;
          const int n0 = std::max(0, -start), n1 = std::min(taps, N - start);
          const float* t0 = ctx.sinc->Row(row[m]) + n0;
          float* h =
              out.data() + m * static_cast<std::size_t>(N) + static_cast<std::size_t>(start + n0);
          AddTaps(h, t0, t0 + taps, g0[m], g1[m], n1 - n0);
        }
      }
    }
  }
}

}  // namespace

void RirOptions::Validate() const {
  // the 8 ms windowed sinc needs at least 2 taps (ALGORITHMS.md §7.2)
  DOASLAM_CHECK_RANGE("RirOptions", fs_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  // 2^24 samples: 350 s at 48 kHz, beyond any room's reverberation
  DOASLAM_CHECK_RANGE("RirOptions", num_samples, 0, (1 << 24));
  DOASLAM_CHECK_OPTION("RirOptions", max_order, max_order >= -1);
  DOASLAM_CHECK_OPTION("RirOptions", min_order, min_order >= 0);
  DOASLAM_CHECK_OPTION("RirOptions", min_order, max_order < 0 || min_order <= max_order);
  DOASLAM_CHECK_OPTION("RirOptions", mic_azimuth_rad, std::isfinite(mic_azimuth_rad));
  DOASLAM_CHECK_OPTION("RirOptions", mic_elevation_rad, std::isfinite(mic_elevation_rad));
  DOASLAM_CHECK_RANGE("RirOptions", sinc_points_per_sample, 8, 4096);
  DOASLAM_CHECK_OPTION("RirOptions", sinc_taps,
                       sinc_taps == 0 ||
                           (sinc_taps >= 2 && sinc_taps <= 4096 && sinc_taps % 2 == 0));
  DOASLAM_CHECK_OPTION("RirOptions", num_threads, num_threads >= 1);
}

int SincTaps(double fs_hz) { return 2 * static_cast<int>(std::lround(0.004 * fs_hz)); }

void AllenBerkleyHighpass(double fs_hz, float* x, int n) {
  // Allen & Berkley 1979 as in rir_generator: poles 2R₁cos W, −R₁²; zeros at 1 and R₁
  const double W = 2.0 * std::numbers::pi * 100.0 / fs_hz;
  const double R1 = std::exp(-W);
  const double B1 = 2.0 * R1 * std::cos(W), B2 = -R1 * R1, A1 = -(1.0 + R1);
  double y0 = 0.0, y1 = 0.0, y2 = 0.0;
  for (int i = 0; i < n; ++i) {
    y2 = y1;
    y1 = y0;
    y0 = B1 * y1 + B2 * y2 + x[i];
    x[i] = static_cast<float>(y0 + A1 * y1 + R1 * y2);
  }
}

RirGenerator::RirGenerator(const ShoeboxRoom& room, const RirOptions& options)
    : room_(room), options_(options) {
  room_.Validate();
  options_.Validate();
  num_samples_ =
      options_.num_samples > 0 ? options_.num_samples : DefaultRirSamples(room_, options_.fs_hz);
  const int taps = options_.sinc_taps > 0 ? options_.sinc_taps : SincTaps(options_.fs_hz);
  sinc_ = std::make_shared<const detail::WindowedSincTable>(taps, options_.sinc_points_per_sample);
}

Eigen::MatrixXf RirGenerator::Compute(const Eigen::Vector3d& source_m,
                                      const Eigen::Matrix3Xd& mics_m) const {
  return Compute(source_m, mics_m,
                 LookDirection(options_.mic_azimuth_rad, options_.mic_elevation_rad));
}

Eigen::MatrixXf RirGenerator::Compute(const Eigen::Vector3d& source_m,
                                      const Eigen::Matrix3Xd& mics_m,
                                      const Eigen::Vector3d& look_dir) const {
  if (mics_m.cols() < 1) throw InputError("microphones: at least one receiver is needed");
  CheckInsideRoom(room_, source_m, "source");
  for (Eigen::Index m = 0; m < mics_m.cols(); ++m) {
    CheckInsideRoom(room_, mics_m.col(m), "microphone " + std::to_string(m));
    CheckSourceApart(source_m, mics_m.col(m), "microphone " + std::to_string(m));
  }
  // lengths in samples, x̃ = x/(c·Ts) (ALGORITHMS.md §7.2)
  const double cTs = room_.c_mps / options_.fs_hz;
  const Eigen::Vector3d s = source_m / cTs, L = room_.size_m / cTs;
  LoopContext ctx{.options = &options_,
                  .num_samples = num_samples_,
                  .sinc = sinc_.get(),
                  .mics = mics_m / cTs,
                  .centre = Eigen::Vector3d::Zero(),
                  .radius = 0.0,
                  .look = look_dir,
                  .rho = DirectivityRho(options_.mic_type),
                  .gain_scale = 1.0 / (4.0 * std::numbers::pi * cTs)};
  ctx.centre = ctx.mics.rowwise().mean();
  ctx.radius = (ctx.mics.colwise() - ctx.centre).colwise().norm().maxCoeff() + 1.0;

  // n_a = ceil(N / (2 L̃_a)) cells per axis
  std::array<std::vector<AxisImage>, 3> axes;
  for (int a = 0; a < 3; ++a) {
    const int n = static_cast<int>(std::ceil(num_samples_ / (2.0 * L[a])));
    axes[static_cast<std::size_t>(a)] =
        AxisImages(s[a], L[a], room_.beta[static_cast<std::size_t>(2 * a)],
                   room_.beta[static_cast<std::size_t>(2 * a + 1)], n, options_.max_order);
  }

  const int M = static_cast<int>(mics_m.cols());
  const int workers = std::min<int>(options_.num_threads, static_cast<int>(axes[0].size()));
  const std::size_t size = static_cast<std::size_t>(M) * static_cast<std::size_t>(num_samples_);
  std::vector<std::vector<float>> buffers(static_cast<std::size_t>(workers),
                                          std::vector<float>(size, 0.0f));
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) {
    threads.emplace_back(AccumulateImages, std::cref(ctx), std::cref(axes[0]), std::cref(axes[1]),
                         std::cref(axes[2]), w, workers,
                         std::ref(buffers[static_cast<std::size_t>(w)]));
  }
  AccumulateImages(ctx, axes[0], axes[1], axes[2], 0, workers, buffers[0]);
  for (auto& t : threads) t.join();
  for (std::size_t w = 1; w < buffers.size(); ++w) {
    for (std::size_t i = 0; i < size; ++i) buffers[0][i] += buffers[w][i];
  }

  Eigen::MatrixXf rir(M, num_samples_);
  for (int m = 0; m < M; ++m) {
    float* h = buffers[0].data() + static_cast<std::size_t>(m) * num_samples_;
    if (options_.highpass) AllenBerkleyHighpass(options_.fs_hz, h, num_samples_);
    rir.row(m) = Eigen::Map<const Eigen::RowVectorXf>(h, num_samples_);
  }
  return rir;
}

Eigen::MatrixXf ComputeRir(const ShoeboxRoom& room, const Eigen::Vector3d& source_m,
                           const Eigen::Matrix3Xd& mics_m, const RirOptions& options) {
  return RirGenerator(room, options).Compute(source_m, mics_m);
}

}  // namespace doaslam::sim
