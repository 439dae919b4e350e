// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Bounded single-producer single-consumer queue of DOA frames with preallocated slots, so the
// audio thread hands frames over without allocating: Push copies into a slot's storage and Pop
// copies out of it, so a slot keeps its storage for good.
#pragma once

#include <condition_variable>
#include <mutex>
#include <vector>

#include "doaslam/doa/doa_localizer.hpp"

namespace doaslam {

class DoaFrameQueue {
 public:
  DoaFrameQueue(int capacity, int num_azimuths, int max_peaks)
      : slots_(static_cast<std::size_t>(capacity)) {
    for (auto& s : slots_) {
      s.weights.resize(num_azimuths);
      s.peaks.reserve(static_cast<std::size_t>(max_peaks));
    }
  }

  /// Blocks while full. Returns false (and drops the frame) once the consumer has closed. Does not
  /// allocate while the frame has at most max_peaks peaks and num_azimuths weights.
  bool Push(const DoaFrame& frame, double t_offset_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [&] { return size_ < slots_.size() || consumer_closed_; });
    if (consumer_closed_) return false;
    DoaFrame& slot = slots_[(head_ + size_) % slots_.size()];
    slot.t_s = frame.t_s + t_offset_s;
    slot.weights = frame.weights;
    slot.peaks.assign(frame.peaks.begin(), frame.peaks.end());
    ++size_;
    not_empty_.notify_one();
    return true;
  }

  /// Blocks while empty and the producer is running. Returns false when empty and finished.
  /// Copies into `out`, which allocates only while `out` has less storage than the frame needs.
  bool Pop(DoaFrame& out) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_empty_.wait(lock, [&] { return size_ > 0 || producer_done_; });
    if (size_ == 0) return false;
    const DoaFrame& slot = slots_[head_];
    out.t_s = slot.t_s;
    out.weights = slot.weights;
    out.peaks.assign(slot.peaks.begin(), slot.peaks.end());
    head_ = (head_ + 1) % slots_.size();
    --size_;
    not_full_.notify_one();
    return true;
  }

  void ProducerDone() {
    std::lock_guard<std::mutex> lock(mutex_);
    producer_done_ = true;
    not_empty_.notify_all();
  }

  void ConsumerClosed() {
    std::lock_guard<std::mutex> lock(mutex_);
    consumer_closed_ = true;
    not_full_.notify_all();
  }

 private:
  std::vector<DoaFrame> slots_;
  std::size_t head_ = 0, size_ = 0;
  bool producer_done_ = false, consumer_closed_ = false;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
};

}  // namespace doaslam
