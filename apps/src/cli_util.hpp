// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Small helpers the subcommands share.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/sim/sequence_generator.hpp"

namespace doaslam::apps {

/// printf-style formatting of one number, for terminal output.
std::string Fmt(const char* format, double value);

/// CLI11 checks for a number > 0 and >= 0 that say so ("must be > 0, got -1"); CLI11's own
/// PositiveNumber prints its range up to 1.8e308.
CLI::Validator Positive();
CLI::Validator NonNegative();
/// Any finite number; one of at least `minimum` ("must be >= 250, got 1"); one in [lo, hi].
CLI::Validator Finite();
CLI::Validator AtLeast(double minimum);
CLI::Validator InRange(double lo, double hi);

/// Makes `app` take exactly one of its subcommands, with an unknown one named ("The following
/// arguments were not expected: frobnicate") rather than reported as no subcommand at all, which
/// is what CLI11's require_subcommand(1) says.
void RequireOneSubcommand(CLI::App& app);

/// Creates the output folder `dir` (and its parents); throws InputError "<option> DIR: exists and is
/// not a folder" when a file is in the way.
void CreateOutputFolder(const std::filesystem::path& dir, const std::string& option);

/// Throws InputError "<option> PATH: ..." for the first output file (option, path; empty paths are
/// skipped) that could not be written (dataset::UnwritableFileReason). Commands
/// call it before anything is computed, so that one bad output path loses no other output.
void RequireOutputFiles(const std::vector<std::pair<std::string, std::string>>& outputs);

/// Throws InputError "<option> PATH: ..." for the first output (option, path; empty paths are
/// skipped) that would write over a part of `seq` (Sequence::Owns), before anything is computed.
void RefuseOutputsInto(const dataset::Sequence& seq,
                       const std::vector<std::pair<std::string, std::string>>& outputs);

/// Worker threads when the user gives none: every core the machine reports, at least 1.
int DefaultThreads();

/// Median of the differences of consecutive timestamps; 0 with fewer than two.
double MedianInterval_s(const std::vector<double>& t_s);

/// The image interval of a sequence: MedianInterval_s of its image timestamps, or 1/30 s (the
/// TUM rate) when there are fewer than two images.
double ImageInterval_s(const std::vector<double>& t_s);

/// Renders `scenario` into `dir` with a progress bar on the terminal (the bar's line ends before
/// this returns).
void GenerateWithProgress(const dataset::Scenario& scenario, const std::filesystem::path& dir,
                          sim::GenerateOptions options);

}  // namespace doaslam::apps
