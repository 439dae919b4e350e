// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "text_lines.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "doaslam/error.hpp"

namespace doaslam::dataset::detail {

namespace {

std::ifstream Open(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const bool is_dir = std::filesystem::is_directory(path, ec);
    throw IoError("cannot open '" + path.string() + "'" +
                  (is_dir ? " (it is a directory)" : " (does the file exist?)"));
  }
  return in;
}

}  // namespace

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in = Open(path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError("cannot read '" + path.string() + "'");
  return buffer.str();
}

std::string ReadFirstLine(const std::filesystem::path& path) {
  std::ifstream in = Open(path);
  std::string line;
  std::getline(in, line);
  if (in.bad()) throw IoError("cannot read '" + path.string() + "'");
  return line;
}

std::vector<TextLine> DataLines(std::string_view content) {
  std::vector<TextLine> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < content.size()) {
    std::size_t end = content.find('\n', start);
    if (end == std::string_view::npos) end = content.size();
    std::string_view text = content.substr(start, end - start);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    ++number;
    const std::size_t first = text.find_first_not_of(" \t");
    if (first != std::string_view::npos && text[first] != '#') {
      lines.push_back({number, text});
    }
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != ',') ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

std::string Where(const std::filesystem::path& file, int line) {
  return file.string() + ":" + std::to_string(line) + ": ";
}

double ParseFinite(std::string_view field, const std::filesystem::path& file, int line,
                   std::string_view what) {
  double value = 0.0;
  const char* begin = field.data();
  const char* end = begin + field.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) {
    throw InputError(Where(file, line) + std::string(what) + ": expected a number, got '" +
                     std::string(field) + "'");
  }
  if (!std::isfinite(value)) {
    throw InputError(Where(file, line) + std::string(what) + ": expected a finite number, got '" +
                     std::string(field) + "'");
  }
  return value;
}

long long ParseInteger(std::string_view field, const std::filesystem::path& file, int line,
                       std::string_view what) {
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size()) {
    throw InputError(Where(file, line) + std::string(what) + ": expected an integer, got '" +
                     std::string(field) + "'");
  }
  return value;
}

std::vector<double> ParseNumbers(const TextLine& line, const std::filesystem::path& file,
                                 std::size_t count) {
  const auto fields = Fields(line.text);
  if (fields.size() != count) {
    throw InputError(Where(file, line.number) + "expected " + std::to_string(count) +
                     " numbers, got " + std::to_string(fields.size()));
  }
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    values.push_back(ParseFinite(fields[i], file, line.number, "field " + std::to_string(i + 1)));
  }
  return values;
}

void CheckIncreasing(double t_s, double previous_t_s, bool allow_equal,
                     const std::filesystem::path& file, int line) {
  const bool ok = allow_equal ? t_s >= previous_t_s : t_s > previous_t_s;
  if (!ok) {
    throw InputError(Where(file, line) + "timestamp " + FormatExact(t_s) + " is not " +
                     (allow_equal ? "at or after" : "after") + " the previous one (" +
                     FormatExact(previous_t_s) + "); timestamps must be " +
                     (allow_equal ? "non-decreasing" : "strictly increasing"));
  }
}

std::string FormatExact(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  DOASLAM_ASSERT(ec == std::errc(), "to_chars cannot fail on a 64-byte buffer");
  return std::string(buffer, ptr);
}

}  // namespace doaslam::dataset::detail
