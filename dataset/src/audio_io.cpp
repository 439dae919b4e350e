// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/audio_io.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include <sndfile.h>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

namespace {

struct SndfileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

// libsndfile reads a file cut short up to its end and notes "data : <header's bytes> (should be
// <bytes present>)" in its log: samples would be missing without a word.
void RequireWholeDataChunk(SNDFILE* f, const std::filesystem::path& file, const SF_INFO& info) {
  char log[8192] = {};
  sf_command(f, SFC_GET_LOG_INFO, log, sizeof(log));
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    long long declared = 0, present = 0;
    if (std::sscanf(line.c_str(), "data : %lld (should be %lld)", &declared, &present) == 2 &&
        present > 0 && declared > present) {
      const double present_s = static_cast<double>(info.frames) / info.samplerate;
      char text[160];
      std::snprintf(text, sizeof(text),
                    "' is truncated: its header announces %.3f s of audio (%lld bytes of samples), "
                    "the file holds %.3f s (%lld bytes)",
                    present_s * static_cast<double>(declared) / static_cast<double>(present),
                    declared, present_s, present);
      throw InputError("'" + file.string() + text);
    }
  }
}

SndfilePtr OpenForRead(const std::filesystem::path& file, SF_INFO* info) {
  *info = SF_INFO{};
  SndfilePtr f(sf_open(file.c_str(), SFM_READ, info));
  if (!f) {
    throw IoError("cannot read sound file '" + file.string() + "': " + sf_strerror(nullptr));
  }
  if (info->frames <= 0) throw InputError("'" + file.string() + "' contains no audio samples");
  RequireWholeDataChunk(f.get(), file, *info);
  return f;
}

}  // namespace

WavInfo ProbeWav(const std::filesystem::path& file) {
  SF_INFO info;
  OpenForRead(file, &info);
  return {static_cast<double>(info.samplerate), info.channels, static_cast<long long>(info.frames)};
}

AudioSignal ReadWav(const std::filesystem::path& file) {
  SF_INFO info;
  auto f = OpenForRead(file, &info);
  AudioSignal signal{.sample_rate_hz = static_cast<double>(info.samplerate),
                     .samples = Eigen::MatrixXf(info.channels, info.frames)};
  const sf_count_t read = sf_readf_float(f.get(), signal.samples.data(), info.frames);
  if (read != info.frames) {
    throw IoError("'" + file.string() + "' is truncated: header says " +
                  std::to_string(info.frames) + " frames, read " + std::to_string(read));
  }
  if (!signal.samples.allFinite()) {
    throw InputError("'" + file.string() + "' contains NaN or infinite samples");
  }
  return signal;
}

void WriteWav(const std::filesystem::path& file, const AudioSignal& signal) {
  if (signal.NumChannels() <= 0 || signal.NumFrames() <= 0) {
    throw InputError("cannot write '" + file.string() + "': the signal is empty");
  }
  if (!signal.samples.allFinite()) {
    throw InputError("cannot write '" + file.string() + "': the signal has NaN or inf samples");
  }
  const double fs_hz = signal.sample_rate_hz;
  if (!(fs_hz >= 1.0 && fs_hz <= std::numeric_limits<int>::max() && fs_hz == std::round(fs_hz))) {
    throw InputError("cannot write '" + file.string() + "': WAV needs an integer sample rate, got " +
                     std::to_string(fs_hz));
  }
  SF_INFO info{};
  info.samplerate = static_cast<int>(fs_hz);
  info.channels = signal.NumChannels();
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  detail::WriteAtomically(file, [&](const std::filesystem::path& tmp) {
    SndfilePtr f(sf_open(tmp.c_str(), SFM_WRITE, &info));
    if (!f) throw IoError("cannot create '" + tmp.string() + "': " + sf_strerror(nullptr));
    // no PEAK chunk: it holds the wall-clock time, and equal signals must give equal files
    sf_command(f.get(), SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
    const sf_count_t written = sf_writef_float(f.get(), signal.samples.data(), signal.NumFrames());
    if (written != signal.NumFrames()) throw IoError("cannot write '" + tmp.string() + "' (disk full?)");
  });
}

AudioStamp ReadAudioStamp(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  const auto lines = detail::DataLines(content);
  if (lines.size() != 1) {
    throw InputError(file.string() + ": expected one line 'timestamp_of_first_sample " +
                     "sample_rate_hz', found " + std::to_string(lines.size()) + " data lines");
  }
  const auto v = detail::ParseNumbers(lines[0], file, 2);
  if (v[1] <= 0) {
    throw InputError(detail::Where(file, lines[0].number) + "sample_rate_hz must be > 0");
  }
  return {v[0], v[1]};
}

void WriteAudioStamp(const std::filesystem::path& file, const AudioStamp& stamp) {
  detail::WriteFileAtomic(file, "# timestamp_of_first_sample sample_rate_hz\n" +
                                    detail::FormatExact(stamp.t_first_sample_s) + " " +
                                    detail::FormatExact(stamp.sample_rate_hz) + "\n");
}

}  // namespace doaslam::dataset
