#include "app/run/checkpoint_file.h"

#include <zlib.h>

#include <cstring>
#include <limits>
#include <utility>

#include "app/io/command_error.h"

namespace app {

namespace {

constexpr char kMagic[] = "ratchet-run-checkpoint\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
// Before format 2 the magic carried the version and there was no checksum.
constexpr char kMagicV1[] = "ratchet-run-checkpoint-1\n";
constexpr std::size_t kFixedSize = kMagicSize + 4 + 8 + 8 + 8 + 8;

template <typename T>
void Put(std::string* out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}
template <typename T>
T Get(const std::string& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  return v;
}

std::uint32_t Crc32(const char* data, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  while (n > 0) {  // zlib takes uInt lengths
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(n, std::numeric_limits<uInt>::max()));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

[[noreturn]] void Refuse(const std::string& path, const std::string& why) {
  throw CommandError(path + ": " + why + "; it is not resumed",
                     "start the run again into an empty directory, or remove " + path +
                         " and the partial outputs beside it");
}

}  // namespace

std::string EncodeRunCheckpoint(const RunCheckpoint& c) {
  std::string out;
  out.reserve(kFixedSize + c.body.size() + 4);
  out.append(kMagic, kMagicSize);
  Put<std::uint32_t>(&out, kRunCheckpointVersion);
  Put<std::uint64_t>(&out, c.scene_hash);
  Put<std::uint64_t>(&out, c.timeseries_bytes);
  Put<double>(&out, c.wall_time_s);
  Put<std::uint64_t>(&out, c.body.size());
  out += c.body;
  Put<std::uint32_t>(&out, Crc32(out.data(), out.size()));
  return out;
}

std::string DecodeRunCheckpointOrWhy(const std::string& data, RunCheckpoint* out) {
  if (data.compare(0, sizeof(kMagicV1) - 1, kMagicV1) == 0) {
    return "a checkpoint of format 1 (an older ratchet, without checksum); this ratchet reads "
           "format " + std::to_string(kRunCheckpointVersion);
  }
  if (data.size() < kMagicSize || data.compare(0, kMagicSize, kMagic) != 0) {
    return "not a ratchet run checkpoint";
  }
  if (data.size() < kFixedSize + 4) {
    return "truncated checkpoint (" + std::to_string(data.size()) + " bytes)";
  }
  const auto version = Get<std::uint32_t>(data, kMagicSize);
  if (version != kRunCheckpointVersion) {
    return "checkpoint format " + std::to_string(version) + "; this ratchet reads format " +
           std::to_string(kRunCheckpointVersion);
  }
  RunCheckpoint c;
  std::size_t at = kMagicSize + 4;
  c.scene_hash = Get<std::uint64_t>(data, at);
  at += 8;
  c.timeseries_bytes = Get<std::uint64_t>(data, at);
  at += 8;
  c.wall_time_s = Get<double>(data, at);
  at += 8;
  const auto body_size = Get<std::uint64_t>(data, at);
  at += 8;
  const std::uint64_t expected = kFixedSize + body_size + 4;
  if (body_size > data.size() || data.size() != expected) {
    return std::string(data.size() < expected ? "truncated" : "damaged") + " checkpoint: " +
           std::to_string(data.size()) + " bytes, the header says " + std::to_string(expected);
  }
  const auto stored = Get<std::uint32_t>(data, data.size() - 4);
  if (Crc32(data.data(), data.size() - 4) != stored) {
    return "corrupt checkpoint: the CRC-32 checksum does not match its content";
  }
  c.body = data.substr(at, body_size);
  *out = std::move(c);
  return "";
}

RunCheckpoint DecodeRunCheckpoint(const std::string& data, const std::string& path) {
  RunCheckpoint c;
  const std::string why = DecodeRunCheckpointOrWhy(data, &c);
  if (!why.empty()) Refuse(path, why);
  return c;
}

}  // namespace app
