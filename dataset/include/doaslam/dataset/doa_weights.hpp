// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace doaslam::dataset {

/// The weight map of a DOA run (`doaslam doa --weights`): the weight of every candidate azimuth in
/// every output frame, from which the adaptive zones of `doaslam` grow (a doa.txt keeps only the
/// peaks).
struct DoaWeightTable {
  std::vector<double> azimuth_deg;  // I candidate azimuths, array frame
  std::vector<double> t_s;          // frame centres on the sequence clock, strictly increasing
  Eigen::MatrixXf weights;          // I x t_s.size()
};

/// Collects a localiser's weights frame by frame into a table.
class DoaWeightTableBuilder {
 public:
  /// The candidates in radians; they are kept in degrees to the micro-degree, so that the
  /// candidate at 0 is not written as -3.2e-15.
  explicit DoaWeightTableBuilder(const Eigen::VectorXd& azimuth_rad);
  /// One frame: its centre on the sequence clock and one weight per candidate.
  void Add(double t_s, const Eigen::VectorXf& weights);
  DoaWeightTable Build() const;

 private:
  std::vector<double> azimuth_deg_;
  std::vector<double> t_s_;
  std::vector<float> values_;  // column-major, one column per frame
};

/// True when the file's first line starts with "timestamp_s,", the header of a weight map (a
/// doa.txt starts with "# timestamp_s"). Throws IoError when the file cannot be read.
bool IsDoaWeightTable(const std::filesystem::path& file);

/// Reads the CSV: a header "timestamp_s,<azimuth_deg>,...,<azimuth_deg>" and one row
/// "<t_s>,<w_1>,...,<w_I>" per frame, timestamps strictly increasing, weights finite and >= 0.
/// Throws InputError "<file>:<line>: ..." otherwise.
DoaWeightTable ReadDoaWeightTable(const std::filesystem::path& file);

/// Writes the CSV atomically with exact numbers (the shortest text that reads back as the same
/// double or float), so a table reads back bit for bit.
void WriteDoaWeightTable(const std::filesystem::path& file, const DoaWeightTable& table);

}  // namespace doaslam::dataset
