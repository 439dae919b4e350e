// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/doa_frame_queue.hpp"

#include <thread>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"

namespace doaslam {
namespace {

constexpr int kAzimuths = 72;
constexpr int kMaxPeaks = 5;

DoaFrame FrameAt(double t_s, int num_peaks) {
  DoaFrame frame;
  frame.t_s = t_s;
  frame.weights = Eigen::VectorXf::Constant(kAzimuths, static_cast<float>(t_s));
  for (int k = 0; k < num_peaks; ++k) frame.peaks.push_back({0.1 * k, 0.5 / (k + 1)});
  return frame;
}

TEST(DoaFrameQueue, HandsFramesOverInOrderOnTheCameraClock) {
  DoaFrameQueue queue(4, kAzimuths, kMaxPeaks);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(queue.Push(FrameAt(0.008 * i, i + 1), 100.0));
  queue.ProducerDone();
  DoaFrame out;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(queue.Pop(out));
    EXPECT_DOUBLE_EQ(out.t_s, 100.0 + 0.008 * i);
    EXPECT_EQ(out.weights, FrameAt(0.008 * i, i + 1).weights);
    EXPECT_EQ(out.peaks, FrameAt(0.008 * i, i + 1).peaks);
  }
  EXPECT_FALSE(queue.Pop(out));
}

TEST(DoaFrameQueue, PushDropsTheFrameOnceTheConsumerHasClosed) {
  DoaFrameQueue queue(1, kAzimuths, kMaxPeaks);
  ASSERT_TRUE(queue.Push(FrameAt(0.0, 1), 0.0));
  // the queue is full: this Push blocks until the consumer closes, then refuses
  std::thread producer([&] { EXPECT_FALSE(queue.Push(FrameAt(0.008, 1), 0.0)); });
  queue.ConsumerClosed();
  producer.join();
}

// The audio thread must not allocate: a slot keeps its storage after a Pop, including a Pop into
// a frame that had none (a swap would hand that empty frame to the slot, and the next Push into
// the slot would allocate its weights and peaks).
TEST(DoaFrameQueue, PushesDoNotAllocateAfterPopsIntoEmptyFrames) {
  DoaFrameQueue queue(3, kAzimuths, kMaxPeaks);
  const DoaFrame frame = FrameAt(0.5, kMaxPeaks);
  std::size_t push_allocations = 0;
  for (int round = 0; round < 3; ++round) {
    const std::size_t before = test::AllocationCount();
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(queue.Push(frame, 0.0));
    push_allocations += test::AllocationCount() - before;
    for (int i = 0; i < 3; ++i) {
      DoaFrame out;
      ASSERT_TRUE(queue.Pop(out));
      EXPECT_EQ(out.peaks.size(), static_cast<std::size_t>(kMaxPeaks));
    }
  }
  EXPECT_EQ(push_allocations, 0u);
}

}  // namespace
}  // namespace doaslam
