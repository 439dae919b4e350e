// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Line-oriented text parsing shared by the TUM-style list readers. Errors read "<file>:<line>: ...".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace doaslam::dataset::detail {

struct TextLine {
  int number = 0;         // 1-based line number in the file
  std::string_view text;  // the line without its terminator
};

/// Reads a whole file; throws IoError naming the path when it cannot be opened or read.
std::string ReadFile(const std::filesystem::path& path);

/// The first line of a file without its '\n' (what a format check needs); throws like ReadFile.
std::string ReadFirstLine(const std::filesystem::path& path);

/// The data lines of a TUM-style text: blank lines and lines starting with '#' are skipped.
std::vector<TextLine> DataLines(std::string_view content);

/// Splits on spaces, tabs and commas (the separators the TUM scripts accept).
std::vector<std::string_view> Fields(std::string_view line);

/// "<file>:<line>: " prefix for messages.
std::string Where(const std::filesystem::path& file, int line);

/// Parses a field as a finite double; throws InputError "<file>:<line>: <what> ...".
double ParseFinite(std::string_view field, const std::filesystem::path& file, int line,
                   std::string_view what);

/// Parses a field as an integer; throws InputError on anything else.
long long ParseInteger(std::string_view field, const std::filesystem::path& file, int line,
                       std::string_view what);

/// Parses exactly `count` finite numbers; throws "<file>:<line>: expected N numbers, got K".
std::vector<double> ParseNumbers(const TextLine& line, const std::filesystem::path& file,
                                 std::size_t count);

/// Throws unless t_s is strictly greater than previous_t_s (non-decreasing when allow_equal).
void CheckIncreasing(double t_s, double previous_t_s, bool allow_equal,
                     const std::filesystem::path& file, int line);

/// Shortest decimal text that reads back as exactly `value` (std::to_chars round-trip form).
std::string FormatExact(double value);

}  // namespace doaslam::dataset::detail
