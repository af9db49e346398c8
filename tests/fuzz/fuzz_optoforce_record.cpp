// Fuzzes the OptoForce datagram path of the receive thread: yumi::optoforce_record_count() decides
// whether a datagram is whole records, then yumi::decode_optoforce_record() decodes each 36-byte
// record. Checks (docs/fuzzing.md):
// - never crashes or reads past the datagram, whatever its size;
// - a datagram is accepted exactly when it is a non-empty whole number of records;
// - decoding is lossless: the record written back big-endian is the received bytes (so the
//   two's-complement counts are read right for every bit pattern);
// - the counts scaled by the sensor's default calibration are finite.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <wrench_balancing/yumi/optoforce_sensor.hpp>

#include "fuzz_check.hpp"

namespace {

using wrench_balancing::yumi::kOptoForceRecordBytes;
using wrench_balancing::yumi::OptoForceRecord;

void put_be32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t records = wrench_balancing::yumi::optoforce_record_count(size);
  const bool whole = size > 0 && size % kOptoForceRecordBytes == 0;
  WB_FUZZ_CHECK(records == (whole ? size / kOptoForceRecordBytes : 0),
                "optoforce_record_count disagrees with 'a non-empty multiple of 36 bytes'");
  const wrench_balancing::yumi::OptoForceConfig calibration;
  for (std::size_t i = 0; i < records; ++i) {
    const std::uint8_t* bytes = data + i * kOptoForceRecordBytes;
    const OptoForceRecord r = wrench_balancing::yumi::decode_optoforce_record(bytes);
    std::array<std::uint8_t, kOptoForceRecordBytes> back{};
    put_be32(&back[0], r.sequence);
    put_be32(&back[4], r.sample_counter);
    put_be32(&back[8], r.status);
    for (std::size_t k = 0; k < 6; ++k) {
      std::uint32_t u = 0;
      std::memcpy(&u, &r.counts[k], sizeof(u));  // the int32's bit pattern
      put_be32(&back[12 + 4 * k], u);
    }
    WB_FUZZ_CHECK(std::memcmp(back.data(), bytes, kOptoForceRecordBytes) == 0,
                  "decode_optoforce_record lost or changed bits");
    for (std::size_t k = 0; k < 3; ++k) {
      WB_FUZZ_CHECK(std::isfinite(r.counts[k] / calibration.counts_per_newton) &&
                        std::isfinite(r.counts[k + 3] / calibration.counts_per_newton_metre),
                    "scaled counts not finite");
    }
  }
  return 0;
}
