// The checkpoint file of a run directory (DIR/checkpoint.bin): the whole state of a run at a
// step boundary, framed so that a damaged or foreign file is refused, never resumed.
//
// Layout (little-endian, as written by this machine):
//   "ratchet-run-checkpoint\n"      magic
//   u32  format version             kRunCheckpointVersion
//   u64  scene hash                 FNV-1a (dem::Fnv1a64) of scene.resolved.yaml
//   u64  timeseries.csv length      [bytes] at the checkpoint (resume cuts the file back to it)
//   f64  wall time                  [s] spent before the checkpoint
//   u64  body length                [bytes]
//   ...  body                       biaxial::BiaxialTest::Save
//   u32  CRC-32 (zlib) of every byte before it
// A flipped bit anywhere fails the CRC; a truncation fails the length; an older format, a file
// of another program or another scene is named as such.
#pragma once

#include <cstdint>
#include <string>

namespace app {

// 2: framed with a CRC; 3: the scene hash is the standard 64-bit FNV-1a (dem/state_hash.h; format
// 2 hashed with a mistyped offset basis).
inline constexpr std::uint32_t kRunCheckpointVersion = 3;

struct RunCheckpoint {
  std::uint64_t scene_hash = 0;
  std::uint64_t timeseries_bytes = 0;
  double wall_time_s = 0;
  std::string body;
};

std::string EncodeRunCheckpoint(const RunCheckpoint& c);

// Throws CommandError naming `path` and what is wrong (not a checkpoint, format version,
// truncated, checksum mismatch).
RunCheckpoint DecodeRunCheckpoint(const std::string& data, const std::string& path);
// The same without throwing: "" and *out filled, or what is wrong with `data`.
std::string DecodeRunCheckpointOrWhy(const std::string& data, RunCheckpoint* out);

}  // namespace app
