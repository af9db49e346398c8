#pragma once
// Hand-built protobuf wire bytes and a minimal wire reader, independent of the protobuf
// library: the tests check field numbers and encodings against the facts, not against our own
// .proto file.

#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace wrench_balancing::yumi::test {

/// Appends protobuf wire-format fields (varint 0, fixed64 1, length-delimited 2, fixed32 5).
class Wire {
 public:
  Wire& varint_field(std::uint32_t field, std::uint64_t value) {
    tag(field, 0);
    varint(value);
    return *this;
  }
  Wire& double_field(std::uint32_t field, double value) {
    tag(field, 1);
    fixed64(value);
    return *this;
  }
  Wire& fixed32_field(std::uint32_t field, std::uint32_t value) {
    tag(field, 5);
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
    return *this;
  }
  Wire& message_field(std::uint32_t field, const Wire& sub) {
    return bytes_field(field, sub.bytes);
  }
  Wire& bytes_field(std::uint32_t field, const std::vector<std::uint8_t>& data) {
    tag(field, 2);
    varint(data.size());
    bytes.insert(bytes.end(), data.begin(), data.end());
    return *this;
  }
  /// repeated double, one tag per element (how the controller sends it).
  Wire& unpacked_doubles(std::uint32_t field, const std::vector<double>& values) {
    for (double v : values) double_field(field, v);
    return *this;
  }
  /// repeated double, packed: one length-delimited field of 8-byte values.
  Wire& packed_doubles(std::uint32_t field, const std::vector<double>& values) {
    Wire payload;
    for (double v : values) payload.fixed64(v);
    return bytes_field(field, payload.bytes);
  }

  std::vector<std::uint8_t> bytes;

 private:
  void tag(std::uint32_t field, std::uint32_t wire_type) { varint((field << 3) | wire_type); }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      bytes.push_back(static_cast<std::uint8_t>(v | 0x80));
      v >>= 7;
    }
    bytes.push_back(static_cast<std::uint8_t>(v));
  }
  void fixed64(double value) {
    std::uint64_t u;
    std::memcpy(&u, &value, sizeof(u));
    for (int k = 0; k < 8; ++k) bytes.push_back(static_cast<std::uint8_t>(u >> (8 * k)));
  }
};

/// One parsed field: varint / fixed64 value or the length-delimited payload.
struct WireField {
  std::uint32_t wire_type = 0;
  std::uint64_t value = 0;
  std::vector<std::uint8_t> payload;
  double as_double() const {
    double d;
    std::memcpy(&d, &value, sizeof(d));
    return d;
  }
};

/// Parses one message level into field number -> occurrences; false on malformed input.
inline bool parse_wire(const std::vector<std::uint8_t>& data,
                       std::multimap<std::uint32_t, WireField>& out) {
  std::size_t i = 0;
  auto varint = [&](std::uint64_t& v) {
    v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (i >= data.size()) return false;
      const std::uint8_t b = data[i++];
      v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return true;
    }
    return false;
  };
  while (i < data.size()) {
    std::uint64_t key;
    if (!varint(key)) return false;
    WireField f;
    f.wire_type = static_cast<std::uint32_t>(key & 7);
    const auto field = static_cast<std::uint32_t>(key >> 3);
    if (f.wire_type == 0) {
      if (!varint(f.value)) return false;
    } else if (f.wire_type == 1) {
      if (i + 8 > data.size()) return false;
      for (int k = 0; k < 8; ++k) f.value |= static_cast<std::uint64_t>(data[i++]) << (8 * k);
    } else if (f.wire_type == 2) {
      std::uint64_t n;
      if (!varint(n) || i + n > data.size()) return false;
      f.payload.assign(data.begin() + static_cast<long>(i),
                       data.begin() + static_cast<long>(i + n));
      i += n;
    } else if (f.wire_type == 5) {
      if (i + 4 > data.size()) return false;
      for (int k = 0; k < 4; ++k) f.value |= static_cast<std::uint64_t>(data[i++]) << (8 * k);
    } else {
      return false;
    }
    out.emplace(field, f);
  }
  return true;
}

/// The doubles of a repeated double field, whether packed or unpacked.
inline std::vector<double> wire_doubles(const std::multimap<std::uint32_t, WireField>& m,
                                        std::uint32_t field) {
  std::vector<double> out;
  auto range = m.equal_range(field);
  for (auto it = range.first; it != range.second; ++it) {
    if (it->second.wire_type == 1) {
      out.push_back(it->second.as_double());
    } else if (it->second.wire_type == 2) {
      const auto& p = it->second.payload;
      for (std::size_t k = 0; k + 8 <= p.size(); k += 8) {
        std::uint64_t u = 0;
        for (int b = 0; b < 8; ++b)
          u |= static_cast<std::uint64_t>(p[k + static_cast<std::size_t>(b)]) << (8 * b);
        double d;
        std::memcpy(&d, &u, sizeof(d));
        out.push_back(d);
      }
    }
  }
  return out;
}

/// The payload of the single length-delimited `field`, parsed; empty if absent.
inline std::multimap<std::uint32_t, WireField> wire_sub(
    const std::multimap<std::uint32_t, WireField>& m, std::uint32_t field) {
  std::multimap<std::uint32_t, WireField> sub;
  auto it = m.find(field);
  if (it != m.end() && it->second.wire_type == 2) parse_wire(it->second.payload, sub);
  return sub;
}

}  // namespace wrench_balancing::yumi::test
