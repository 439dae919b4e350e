// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Built-in scenarios mirroring the paper's experiments (docs/SCENARIOS.md): sp1..sp5 (observer
// and five Spark-T-sized robots), mo1..mo4 (two AGVs, one carrying the sensor), static, silent,
// crowded.
#include <map>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/error.hpp"

namespace doaslam::dataset {

namespace {

constexpr const char* kRoom = R"(room:
  size_m: [6, 5, 3]
  t60_s: 0.4
clutter:
  - {kind: box, position_m: [0.5, 4.4], size_m: [0.6, 0.8, 0.9]}
  - {kind: box, position_m: [5.5, 0.6], size_m: [0.8, 0.6, 0.7], yaw_deg: 15}
  - {kind: shelf, position_m: [0.25, 2.0], size_m: [0.4, 1.2, 1.6]}
  - {kind: pillar, position_m: [5.4, 4.4], size_m: [0.35, 3.0]}
  - {kind: poster, wall: "y=Ly", position_m: [3.0, 1.4], size_m: [1.2, 0.8]}
  - {kind: poster, wall: "x=Lx", position_m: [2.5, 1.2], size_m: [0.9, 0.7]}
camera: {width: 640, height: 480, fovy_deg: 60, rate_hz: 30}
audio: {sample_rate_hz: 16000, ambient_db_spl: 30}
)";

constexpr const char* kSpRig = R"(rig:
  camera_height_m: 0.5
  camera_pitch_deg: 8
  motion:
    waypoints: [[0, 1.0, 1.0, 60], [10, 1.6, 1.0, 80], [20, 2.6, 1.1, 100], [30, 3.4, 1.0, 120]]
)";

const std::map<std::string, std::string>& Texts() {
  static const std::map<std::string, std::string> texts = {
      {"sp1", std::string("name: sp1\nduration_s: 30\nseed: 1\n") + kRoom + kSpRig + R"(robots:
  - {name: spark1, motion: {path: {points: [[1.5, 3.0], [4.5, 3.0]], speed_mps: 0.3, loop: true}}}
  - {name: spark2, motion: {random_walk: {start_m: [2.5, 3.8], speed_mps: 0.25, seed: 1}}}
  - {name: spark3, motion: {random_walk: {start_m: [4.0, 2.2], speed_mps: 0.3, seed: 2}}}
  - {name: spark4, motion: {path: {points: [[3.0, 2.0], [3.0, 4.3]], speed_mps: 0.2, loop: true}}}
  - {name: spark5, motion: {static: {position_m: [4.8, 3.8], yaw_deg: 200}}}
)"},
      {"sp2", std::string("name: sp2\nduration_s: 20\nseed: 2\n") + kRoom + kSpRig + R"(robots:
  - {name: spark1, motion: {random_walk: {start_m: [1.5, 3.5], speed_mps: 0.35, seed: 11}}}
  - {name: spark2, motion: {random_walk: {start_m: [2.8, 3.9], speed_mps: 0.35, seed: 12}}}
  - {name: spark3, motion: {random_walk: {start_m: [4.2, 3.5], speed_mps: 0.35, seed: 13}}}
  - {name: spark4, motion: {random_walk: {start_m: [3.5, 2.3], speed_mps: 0.35, seed: 14}}}
  - {name: spark5, motion: {random_walk: {start_m: [2.0, 2.4], speed_mps: 0.35, seed: 15}}}
)"},
      {"sp3", std::string("name: sp3\nduration_s: 20\nseed: 3\n") + kRoom + kSpRig + R"(robots:
  - name: spark1
    motion: {waypoints: [[0, 1.2, 2.2], [6, 4.5, 2.4], [12, 4.4, 3.8], [18, 1.3, 3.6]]}
  - {name: spark2, motion: {path: {points: [[1.5, 4.1], [4.6, 4.1]], speed_mps: 0.4, loop: true}}}
  - {name: spark3,
     motion: {path: {points: [[2.2, 2.0], [3.8, 3.0], [2.2, 3.6]], speed_mps: 0.3, loop: true}}}
  - {name: spark4, motion: {random_walk: {start_m: [4.5, 3.1], speed_mps: 0.2, seed: 21}}}
  - {name: spark5, sound: silent, motion: {static: {position_m: [1.4, 2.9], yaw_deg: 30}}}
)"},
      {"sp4", std::string("name: sp4\nduration_s: 20\nseed: 4\n") + kRoom + R"(rig:
  camera_height_m: 0.5
  camera_pitch_deg: 8
  motion: {static: {position_m: [3.0, 0.8], yaw_deg: 90}}
robots:
  - {name: spark1, motion: {path: {points: [[1.0, 2.0], [5.0, 2.0]], speed_mps: 0.5, loop: true}}}
  - {name: spark2, motion: {path: {points: [[5.0, 3.2], [1.0, 3.2]], speed_mps: 0.4, loop: true}}}
  - {name: spark3, motion: {random_walk: {start_m: [2.0, 4.0], speed_mps: 0.3, seed: 31}}}
  - {name: spark4, motion: {random_walk: {start_m: [4.0, 4.0], speed_mps: 0.3, seed: 32}}}
  - {name: spark5, motion: {random_walk: {start_m: [3.0, 2.6], speed_mps: 0.3, seed: 33}}}
)"},
      {"sp5", std::string("name: sp5\nduration_s: 20\nseed: 5\n") + kRoom + R"(rig:
  camera_height_m: 0.5
  camera_pitch_deg: 8
  motion: {path: {points: [[1.0, 1.0], [3.0, 1.2], [4.6, 2.0]], speed_mps: 0.2, loop: true}}
robots:
  - {name: spark1, motion: {random_walk: {start_m: [1.5, 3.0], speed_mps: 0.5, seed: 41}}}
  - {name: spark2, motion: {random_walk: {start_m: [2.5, 4.0], speed_mps: 0.5, seed: 42}}}
  - {name: spark3, motion: {random_walk: {start_m: [3.5, 3.2], speed_mps: 0.5, seed: 43}}}
  - {name: spark4, motion: {random_walk: {start_m: [4.5, 4.0], speed_mps: 0.5, seed: 44}}}
  - {name: spark5, motion: {random_walk: {start_m: [4.0, 2.8], speed_mps: 0.5, seed: 45}}}
)"},
      {"mo1", R"(name: mo1
duration_s: 20
seed: 6
room: {size_m: [8, 6, 3], t60_s: 0.5}
clutter:
  - {kind: box, position_m: [0.6, 5.3], size_m: [0.8, 0.8, 1.0]}
  - {kind: pillar, position_m: [7.4, 5.4], size_m: [0.4, 3.0]}
  - {kind: poster, wall: "y=Ly", position_m: [4.0, 1.4], size_m: [1.5, 1.0]}
camera: {width: 640, height: 480, fovy_deg: 60, rate_hz: 30}
rig:
  size_m: [0.9, 0.6, 0.4]
  camera_height_m: 0.7
  camera_pitch_deg: 5
  motion: {waypoints: [[0, 2.0, 1.2, 70], [20, 5.0, 1.3, 100]]}
robots:
  - {name: agv, model: agv,
     motion: {path: {points: [[1.2, 3.8], [6.8, 3.8]], speed_mps: 0.5, loop: true}}}
)"},
      {"mo2", R"(name: mo2
duration_s: 20
seed: 7
room: {size_m: [8, 6, 3], t60_s: 0.5}
clutter:
  - {kind: box, position_m: [7.3, 0.7], size_m: [0.8, 0.8, 1.0]}
  - {kind: poster, wall: "y=Ly", position_m: [4.0, 1.4], size_m: [1.5, 1.0]}
rig:
  size_m: [0.9, 0.6, 0.4]
  camera_height_m: 0.7
  camera_pitch_deg: 5
  motion: {static: {position_m: [4.0, 1.0], yaw_deg: 90}}
robots:
  - {name: agv, model: agv,
     motion: {path: {points: [[1.5, 3.0], [6.5, 3.0], [6.5, 4.8], [1.5, 4.8]], speed_mps: 0.6,
                     loop: true}}}
)"},
      {"mo3", R"(name: mo3
duration_s: 20
seed: 8
room: {size_m: [8, 6, 3], t60_s: 0.6}
clutter:
  - {kind: pillar, position_m: [4.0, 3.0], size_m: [0.4, 3.0]}
  - {kind: poster, wall: "x=Lx", position_m: [3.0, 1.3], size_m: [1.2, 0.9]}
rig:
  size_m: [0.9, 0.6, 0.4]
  camera_height_m: 0.7
  camera_pitch_deg: 5
  motion: {waypoints: [[0, 1.2, 1.2, 30], [10, 3.6, 1.3, 90], [20, 6.0, 1.2, 150]]}
robots:
  - {name: agv, model: agv, motion: {random_walk: {start_m: [5.5, 4.5], speed_mps: 0.5, seed: 3}}}
)"},
      {"mo4", R"(name: mo4
duration_s: 20
seed: 9
room: {size_m: [10, 7, 3.5], t60_s: 0.7}
clutter:
  - {kind: box, position_m: [9.3, 6.3], size_m: [0.8, 0.8, 1.2]}
  - {kind: poster, wall: "y=Ly", position_m: [5.0, 1.5], size_m: [2.0, 1.0]}
rig:
  size_m: [0.9, 0.6, 0.4]
  camera_height_m: 0.7
  camera_pitch_deg: 5
  motion: {waypoints: [[0, 2.0, 1.5, 45], [10, 4.0, 2.0, 60], [20, 6.0, 2.0, 90]]}
robots:
  - {name: agv, model: agv, sound: large-wheeled,
     motion: {waypoints: [[0, 8.5, 5.5], [10, 3.0, 5.0], [20, 8.0, 4.0]]}}
)"},
      {"static", std::string("name: static\nduration_s: 20\nseed: 10\n") + kRoom + R"(rig:
  camera_height_m: 0.5
  camera_pitch_deg: 8
  motion: {waypoints: [[0, 1.5, 1.0, 45], [10, 2.5, 1.2, 90], [20, 3.5, 1.0, 135]]}
)"},
      {"silent",
       std::string("name: silent\nduration_s: 20\nseed: 11\n") + kRoom + kSpRig + R"(robots:
  - {name: spark1, sound: silent,
     motion: {random_walk: {start_m: [1.5, 3.5], speed_mps: 0.35, seed: 51}}}
  - {name: spark2, sound: silent,
     motion: {random_walk: {start_m: [3.0, 3.9], speed_mps: 0.35, seed: 52}}}
  - {name: spark3, sound: silent,
     motion: {path: {points: [[1.5, 2.5], [4.5, 2.5]], speed_mps: 0.3, loop: true}}}
)"},
      {"crowded",
       std::string("name: crowded\nduration_s: 20\nseed: 12\n") + kRoom + kSpRig + R"(robots:
  - {name: spark1, motion: {random_walk: {start_m: [1.2, 2.6], speed_mps: 0.3, seed: 61}}}
  - {name: spark2, motion: {random_walk: {start_m: [2.2, 2.6], speed_mps: 0.3, seed: 62}}}
  - {name: spark3, motion: {random_walk: {start_m: [3.2, 2.6], speed_mps: 0.3, seed: 63}}}
  - {name: spark4, motion: {random_walk: {start_m: [4.2, 2.6], speed_mps: 0.3, seed: 64}}}
  - {name: spark5, motion: {random_walk: {start_m: [1.8, 3.6], speed_mps: 0.3, seed: 65}}}
  - {name: spark6, motion: {random_walk: {start_m: [2.8, 3.6], speed_mps: 0.3, seed: 66}}}
  - {name: spark7, motion: {random_walk: {start_m: [3.8, 3.6], speed_mps: 0.3, seed: 67}}}
  - {name: box8, model: box, motion: {random_walk: {start_m: [4.6, 4.0], speed_mps: 0.3, seed: 68}}}
  - {name: cyl9, model: cylinder, sound: silent,
     motion: {path: {points: [[1.3, 4.3], [3.5, 4.3]], speed_mps: 0.25, loop: true}}}
)"},
  };
  return texts;
}

}  // namespace

std::vector<std::string> BuiltinScenarioNames() {
  return {"sp1", "sp2", "sp3", "sp4", "sp5", "mo1", "mo2", "mo3", "mo4", "static", "silent",
          "crowded"};
}

std::string BuiltinScenarioText(const std::string& name) {
  const auto it = Texts().find(name);
  if (it == Texts().end()) {
    std::string known;
    for (const auto& n : BuiltinScenarioNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown built-in scenario '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

Scenario BuiltinScenario(const std::string& name) {
  return ParseScenario(BuiltinScenarioText(name), "builtin:" + name, {});
}

}  // namespace doaslam::dataset
