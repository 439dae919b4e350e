// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/sensor_model.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

constexpr double kReferencePressure_pa = 20e-6;  // 0 dB SPL

}  // namespace

double DbSplToPascal(double level_db_spl) {
  return kReferencePressure_pa * std::pow(10.0, level_db_spl / 20.0);
}

double PascalToDbSpl(double p_rms_pa) {
  return 20.0 * std::log10(p_rms_pa / kReferencePressure_pa);
}

double RmsDbfs(const Eigen::Ref<const Eigen::VectorXf>& x) {
  if (x.size() == 0) return -std::numeric_limits<double>::infinity();
  const double rms = std::sqrt(x.cast<double>().squaredNorm() / static_cast<double>(x.size()));
  return 20.0 * std::log10(std::sqrt(2.0) * rms);
}

void SensorOptions::Validate() const {
  // sensitivities of real microphones lie far inside these; the level model is in dB
  DOASLAM_CHECK_RANGE("SensorOptions", dbfs_at_94_db_spl, -200.0, 94.0);
  DOASLAM_CHECK_RANGE("SensorOptions", self_noise_db_spl, -100.0, 200.0);
  if (output_rate_hz != 0.0) {  // 0 keeps the input rate
    DOASLAM_CHECK_RANGE("SensorOptions", output_rate_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  }
}

double FullScalePerPascal(const SensorOptions& options) {
  // a sine of RMS p(94 dB) has peak √2·p and must read dbfs_at_94_db_spl
  return std::pow(10.0, options.dbfs_at_94_db_spl / 20.0) / (std::sqrt(2.0) * DbSplToPascal(94.0));
}

SensorOutput Digitize(const AudioSignal& pressure_pa, const SensorOptions& options) {
  options.Validate();
  if (!pressure_pa.samples.allFinite()) {
    throw InputError("Digitize: the pressure signal has a non-finite sample");
  }
  const double gain = FullScalePerPascal(options);
  SensorOutput out{
      .signal = {.sample_rate_hz = pressure_pa.sample_rate_hz,
                 .samples = (gain * pressure_pa.samples.cast<double>()).cast<float>()}};
  if (options.add_self_noise) {
    // white noise of self_noise_db_spl, as the same pressure-to-full-scale gain sees it
    std::mt19937_64 rng(options.seed);
    std::normal_distribution<double> normal(0.0, gain * DbSplToPascal(options.self_noise_db_spl));
    for (Eigen::Index n = 0; n < out.signal.samples.cols(); ++n) {
      for (Eigen::Index m = 0; m < out.signal.samples.rows(); ++m) {
        out.signal.samples(m, n) += static_cast<float>(normal(rng));
      }
    }
  }
  // clipping: count, report the peak, then hard-limit
  const float peak =
      out.signal.samples.size() > 0 ? out.signal.samples.cwiseAbs().maxCoeff() : 0.0f;
  out.peak_dbfs = 20.0 * std::log10(static_cast<double>(peak));
  out.num_clipped_samples = (out.signal.samples.array().abs() > 1.0f).count();
  out.signal.samples = out.signal.samples.cwiseMax(-1.0f).cwiseMin(1.0f);
  // host-side rate conversion, e.g. 48 kHz → 16 kHz
  if (options.output_rate_hz > 0.0 && out.signal.NumFrames() > 0) {
    try {
      out.signal = Resample(out.signal, options.output_rate_hz);
    } catch (const InputError& e) {
      throw InputError("SensorOptions::output_rate_hz: " + std::string(e.what()));
    }
  }
  return out;
}

}  // namespace doaslam::sim
