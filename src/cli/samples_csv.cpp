#include "samples_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

namespace wrench_balancing::cli {
namespace {

// The columns of a preprocessed sample (tray frame T, SI units), in the order they are read.
const std::array<const char*, 19> kSampleColumns{
    "t",     "f1x",   "f1y",   "f1z", "tau1x", "tau1y", "tau1z", "f2x", "f2y", "f2z",
    "tau2x", "tau2y", "tau2z", "p1x", "p1y",   "p1z",   "p2x",   "p2y", "p2z"};

}  // namespace

SampleReader::SampleReader(std::istream& in, std::string source)
    : in_(in), source_(std::move(source)) {
  std::string line;
  while (next_line(line)) {
    const std::vector<std::string> names = split(line);
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (seen.count(names[i])) {
        throw error(i, "duplicate column '" + names[i] + "'");
      }
      seen[names[i]] = i;
    }
    for (std::size_t k = 0; k < kSampleColumns.size(); ++k) {
      const auto it = seen.find(kSampleColumns[k]);
      if (it == seen.end()) {
        throw UsageError(source_ + ":" + std::to_string(line_number_) + ": the header has no '" +
                         kSampleColumns[k] + "' column (expected " + expected_header() + ")");
      }
      index_[k] = it->second;
      seen.erase(it);
    }
    if (!seen.empty()) {
      throw error(seen.begin()->second, "unknown column '" + seen.begin()->first + "' (expected " +
                                            expected_header() + ")");
    }
    width_ = names.size();
    return;
  }
  throw UsageError(source_ + ": the file is empty (expected a header " + expected_header() + ")");
}

bool SampleReader::next(double& t, estimation::ComMeasurement& m) {
  std::string line;
  if (!next_line(line)) return false;
  const std::vector<std::string> fields = split(line);
  if (fields.size() != width_) {
    throw UsageError(source_ + ":" + std::to_string(line_number_) + ": " +
                     std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(width_));
  }
  std::array<double, 19> v{};
  for (std::size_t k = 0; k < kSampleColumns.size(); ++k) {
    const std::string& text = fields[index_[k]];
    char* end = nullptr;
    errno = 0;
    v[k] = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
      throw error(index_[k], "'" + text + "' is not a number (column '" + kSampleColumns[k] + "')");
    }
  }
  t = v[0];
  if (!std::isfinite(t)) throw error(index_[0], "the time t must be finite");
  m.f1 = Vector3(v[1], v[2], v[3]);
  m.tau1 = Vector3(v[4], v[5], v[6]);
  m.f2 = Vector3(v[7], v[8], v[9]);
  m.tau2 = Vector3(v[10], v[11], v[12]);
  m.p1 = Vector3(v[13], v[14], v[15]);
  m.p2 = Vector3(v[16], v[17], v[18]);
  return true;
}

std::vector<std::string> SampleReader::split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  for (auto& f : fields) {  // trim spaces
    const auto b = f.find_first_not_of(" \t");
    const auto e = f.find_last_not_of(" \t");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  return fields;
}

std::string SampleReader::expected_header() {
  std::string h;
  for (const char* c : kSampleColumns) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

UsageError SampleReader::error(std::size_t column, const std::string& what) const {
  return UsageError(source_ + ":" + std::to_string(line_number_) + ": column " +
                    std::to_string(column + 1) + ": " + what);
}

bool SampleReader::next_line(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_number_;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    return true;
  }
  return false;
}

}  // namespace wrench_balancing::cli
