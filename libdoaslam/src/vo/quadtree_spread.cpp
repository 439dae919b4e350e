// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "vo/quadtree_spread.hpp"

#include <algorithm>
#include <cmath>

namespace doaslam::vo::detail {

namespace {

struct Node {
  cv::Rect2f box;
  std::vector<int> members;
};

// children of a node, each holding the points inside its quarter; empty children are dropped
void Split(const Node& node, const std::vector<cv::KeyPoint>& kps, std::vector<Node>& out) {
  const float hw = node.box.width * 0.5f;
  const float hh = node.box.height * 0.5f;
  Node child[4];
  for (int q = 0; q < 4; ++q) {
    child[q].box =
        cv::Rect2f(node.box.x + ((q & 1) ? hw : 0.f), node.box.y + ((q & 2) ? hh : 0.f), hw, hh);
  }
  for (int i : node.members) {
    const cv::Point2f& p = kps[static_cast<std::size_t>(i)].pt;
    const int q = (p.x >= node.box.x + hw ? 1 : 0) + (p.y >= node.box.y + hh ? 2 : 0);
    child[q].members.push_back(i);
  }
  for (auto& c : child) {
    if (!c.members.empty()) out.push_back(std::move(c));
  }
}

}  // namespace

std::vector<cv::KeyPoint> QuadtreeSpread(const std::vector<cv::KeyPoint>& keypoints,
                                         const cv::Rect2f& area, int target) {
  if (keypoints.empty() || target <= 0) return {};
  const std::size_t n_target = static_cast<std::size_t>(target);

  // roots: round(W/H) square-ish columns (one for 4:3 images)
  const int n_roots = std::max(1, static_cast<int>(std::lround(area.width / area.height)));
  const float root_w = area.width / static_cast<float>(n_roots);
  std::vector<Node> nodes(static_cast<std::size_t>(n_roots));
  for (int r = 0; r < n_roots; ++r) {
    nodes[static_cast<std::size_t>(r)].box =
        cv::Rect2f(area.x + root_w * static_cast<float>(r), area.y, root_w, area.height);
  }
  for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
    const float x = keypoints[static_cast<std::size_t>(i)].pt.x - area.x;
    const int r = std::clamp(static_cast<int>(x / root_w), 0, n_roots - 1);
    nodes[static_cast<std::size_t>(r)].members.push_back(i);
  }
  std::erase_if(nodes, [](const Node& n) { return n.members.empty(); });

  // split rounds until the target is reached or nothing divides further
  while (nodes.size() < n_target) {
    std::size_t n_divisible = 0;
    for (const auto& n : nodes) n_divisible += n.members.size() > 1 ? 1 : 0;
    if (n_divisible == 0) break;
    std::vector<Node> next;
    if (nodes.size() + 3 * n_divisible <= n_target) {
      for (const auto& n : nodes) {
        if (n.members.size() > 1) {
          Split(n, keypoints, next);
        } else {
          next.push_back(n);
        }
      }
    } else {
      // the last round: split the most populated nodes first, stop once the target is met
      std::stable_sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) {
        return a.members.size() > b.members.size();
      });
      std::size_t i = 0;
      for (; i < nodes.size() && next.size() + (nodes.size() - i) < n_target; ++i) {
        if (nodes[i].members.size() > 1) {
          Split(nodes[i], keypoints, next);
        } else {
          next.push_back(nodes[i]);
        }
      }
      for (; i < nodes.size(); ++i) next.push_back(nodes[i]);
      nodes = std::move(next);
      break;
    }
    nodes = std::move(next);
  }

  // strongest point per node, then at most `target` of them by response
  std::vector<cv::KeyPoint> out;
  out.reserve(nodes.size());
  for (const auto& n : nodes) {
    int best = n.members.front();
    for (int i : n.members) {
      if (keypoints[static_cast<std::size_t>(i)].response >
          keypoints[static_cast<std::size_t>(best)].response) {
        best = i;
      }
    }
    out.push_back(keypoints[static_cast<std::size_t>(best)]);
  }
  if (out.size() > n_target) {
    std::stable_sort(out.begin(), out.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
      return a.response > b.response;
    });
    out.resize(n_target);
  }
  return out;
}

}  // namespace doaslam::vo::detail
