#include "app/run/compression_cache.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/formats/scene_file.h"
#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/csv.h"
#include "app/io/version.h"
#include "app/run/checkpoint_file.h"
#include "app/run/run_dir.h"
#include "app/run/stop_signals.h"
#include "dem/state_hash.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// The body of an entry, inside the run-checkpoint frame: this magic, then u64 length + key text,
// u64 length + timeseries rows, f64 the time step [t_s] of the first loading stage of the run
// that computed it (in force when the state was saved), then the test's state to the end.
constexpr char kEntryMagic[] = "ratchet-shared-compression-1\n";
constexpr std::size_t kEntryMagicSize = sizeof(kEntryMagic) - 1;

bool IsLeading(biaxial::StageKind k) {
  return k == biaxial::StageKind::kCompression || k == biaxial::StageKind::kHold;
}

std::string Hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::uint64_t Fnv(const std::string& s) {
  dem::Fnv1a64 h;
  h.Bytes(s.data(), s.size());
  return h.digest();
}

void PutString(std::string* out, const std::string& s) {
  const std::uint64_t n = s.size();
  out->append(reinterpret_cast<const char*>(&n), sizeof(n));
  *out += s;
}

// Reads a PutString field at *at; false when the body is too short.
bool GetString(const std::string& in, std::size_t* at, std::string* s) {
  std::uint64_t n = 0;
  if (in.size() < *at + sizeof(n)) return false;
  std::memcpy(&n, in.data() + *at, sizeof(n));
  *at += sizeof(n);
  if (n > in.size() - *at) return false;
  *s = in.substr(*at, n);
  *at += n;
  return true;
}

// flock(2) on DIR/<key>.lock for as long as it lives. Waits for the holder (another thread or
// process computing the same packing), polling so that a stop signal is seen while waiting.
class KeyLock {
 public:
  KeyLock(const std::string& path, bool handle_signals) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw CommandError(path + ": cannot create the lock of a shared compression: " +
                         std::strerror(errno));
    }
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK && errno != EINTR) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        throw CommandError(path + ": cannot lock: " + why);
      }
      if (handle_signals && StopRequested() != 0) {
        ::close(fd_);
        fd_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~KeyLock() {
    if (fd_ >= 0) ::close(fd_);  // drops the lock
  }
  KeyLock(const KeyLock&) = delete;
  KeyLock& operator=(const KeyLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Records the compression's samples and stops the test, by throwing Reached, at the checkpoint
// that follows the end of the last shared stage.
class PackingRecorder : public biaxial::BiaxialObserver {
 public:
  struct Reached {};
  PackingRecorder(std::size_t stages, bool handle_signals)
      : stages_(static_cast<int>(stages)), handle_signals_(handle_signals) {}
  void OnSample(const biaxial::SampleRow& row) override { timeseries += TimeseriesLine(row); }
  void OnCheckpoint(const biaxial::BiaxialTest& test) override {
    if (test.current_stage() != stages_) return;
    std::ostringstream out(std::ios::binary);
    test.Save(out);
    state = out.str();
    throw Reached{};
  }
  bool KeepGoing() override { return !(handle_signals_ && StopRequested() != 0); }

  std::string timeseries = TimeseriesHeader();
  std::string state;

 private:
  int stages_;
  bool handle_signals_;
};

struct Entry {
  double wall_time_s = 0;
  double saved_dt = 0;  // [t_s]
  std::string timeseries, state;
};

// Reads and checks an entry; "" and *e filled, or why it cannot be used.
std::string ReadEntry(const std::string& path, const CompressionKey& key, Entry* e) {
  std::string data;
  try {
    data = rio::ReadWholeFile(path, std::uint64_t{16} << 30);
  } catch (const std::exception& ex) {
    return std::string("cannot read it: ") + ex.what();
  }
  RunCheckpoint c;
  const std::string why = DecodeRunCheckpointOrWhy(data, &c);
  if (!why.empty()) return why;
  if (c.body.compare(0, kEntryMagicSize, kEntryMagic) != 0) return "not a shared compression";
  std::size_t at = kEntryMagicSize;
  std::string text;
  if (!GetString(c.body, &at, &text) || !GetString(c.body, &at, &e->timeseries)) {
    return "truncated body";
  }
  if (c.scene_hash != Fnv(key.text) || text != key.text) {
    return "the packing of another scene (its key text differs)";
  }
  if (e->timeseries.size() != c.timeseries_bytes) return "timeseries rows of the wrong length";
  if (c.body.size() < at + sizeof(double)) return "truncated body";
  std::memcpy(&e->saved_dt, c.body.data() + at, sizeof(double));
  at += sizeof(double);
  if (!(e->saved_dt > 0)) return "no time step";
  e->state = c.body.substr(at);
  e->wall_time_s = c.wall_time_s;
  return "";
}

// Runs the shared stages of `def` on a test of its own. False when a stop signal came first.
bool Compute(const biaxial::BiaxialDef& def, const CompressionKey& key, bool handle_signals,
             Entry* e) {
  const auto start = std::chrono::steady_clock::now();
  biaxial::BiaxialTest producer(def);
  PackingRecorder rec(key.stages, handle_signals);
  try {
    producer.Run(&rec);
    // Run() returns only when the observer stopped it (a loading stage always follows).
    return false;
  } catch (const PackingRecorder::Reached&) {
  }
  e->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  e->timeseries = std::move(rec.timeseries);
  e->state = std::move(rec.state);
  e->saved_dt = def.StageDt(key.stages);
  return true;
}

void WriteEntry(const std::string& path, const CompressionKey& key, const Entry& e) {
  std::string body(kEntryMagic, kEntryMagicSize);
  PutString(&body, key.text);
  PutString(&body, e.timeseries);
  body.append(reinterpret_cast<const char*>(&e.saved_dt), sizeof(double));
  body += e.state;
  try {
    rio::WriteFileAtomically(
        path, EncodeRunCheckpoint({Fnv(key.text), e.timeseries.size(), e.wall_time_s, body}));
  } catch (const std::exception& ex) {
    throw CommandError(ex.what());
  }
}

bool Restore(const Entry& e, biaxial::BiaxialTest* test, std::string* why) {
  std::istringstream in(e.state, std::ios::binary);
  try {
    test->RestoreSavedAt(in, e.saved_dt);
  } catch (const std::exception& ex) {
    *why = std::string("the engine refuses its state: ") + ex.what();
    return false;
  }
  return true;
}

// Removes what a process killed while writing the entry left (<key>.bin.tmp.PID); called with
// the key's lock held, so nobody is writing it now.
void RemoveStaleTemporaries(const fs::path& dir, const std::string& entry_name) {
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind(entry_name + ".tmp.", 0) == 0) fs::remove(f.path(), ec);
  }
}

}  // namespace

std::optional<CompressionKey> SharedCompressionKey(const biaxial::BiaxialDef& def) {
  std::size_t first = 0;
  while (first < def.stages.size() && IsLeading(def.stages[first].kind)) ++first;
  if (first == 0 || first == def.stages.size()) return std::nullopt;
  biaxial::BiaxialDef cut = def;
  cut.name = "shared-compression";
  cut.stages.resize(first);
  for (biaxial::StageDef& s : cut.stages) s.name = biaxial::ToString(s.kind);
  cut.output = biaxial::OutputDef{};
  cut.output.sample_interval = def.output.sample_interval;
  cut.analysis = biaxial::AnalysisDef{};
  // The packing does not depend on the thread count (dem/thread_team.h: bit-identical at any),
  // so members that differ only in numerics.threads share one entry.
  cut.numerics.threads = 0;
  std::string text = "# the packing at the start of the first loading stage depends on\n";
  text += "program: ratchet " + std::string(Version()) + "\n";
  text += "first_loading_stage: " + std::to_string(first) + "\n";
  // The entry holds rows of timeseries.csv: a change of its columns is a new entry.
  text += "timeseries_columns: " + TimeseriesHeader();
  if (!def.sample.particle_file.empty()) {
    text += "sample_file_fnv1a: " + Hex(Fnv(rio::ReadWholeFile(def.sample.particle_file))) + "\n";
  }
  // The entry's state is saved after the switch to the loading stage's integrator (the engine
  // drops or zeroes Gear's higher derivatives there, dem/integrator.h), so a loading stage that
  // changes the integrator has its own entry. (Absent from the text otherwise: the keys of
  // scenes without a stage integrator are those of before it existed.)
  const dem::IntegratorType loading = def.StageIntegrator(first);
  if (loading != def.StageIntegrator(first - 1)) {
    text += "loading_stage_integrator: " + std::string(dem::ToString(loading)) + "\n";
  }
  text += "scene:\n" + ResolvedSceneYaml(cut);
  CompressionKey key;
  key.stages = first;
  key.hex = Hex(Fnv(text));
  key.text = std::move(text);
  return key;
}

std::optional<SharedCompression> StartFromSharedCompression(const biaxial::BiaxialDef& def,
                                                            const CompressionKey& key,
                                                            const std::string& cache_dir,
                                                            bool handle_signals,
                                                            biaxial::BiaxialTest* test) {
  const fs::path dir(cache_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw CommandError(cache_dir + ": cannot create the compression cache: " + ec.message());
  const std::string entry_name = key.hex + ".bin";
  SharedCompression out;
  out.entry_path = (dir / entry_name).string();
  const KeyLock lock((dir / (key.hex + ".lock")).string(), handle_signals);
  if (!lock.held()) return std::nullopt;
  RemoveStaleTemporaries(dir, entry_name);
  Entry e;
  if (fs::exists(out.entry_path)) {
    std::string why = ReadEntry(out.entry_path, key, &e);
    if (why.empty() && Restore(e, test, &why)) {
      out.wall_time_s = e.wall_time_s;
      out.timeseries = std::move(e.timeseries);
      return out;
    }
    std::cerr << "ratchet: warning: " << out.entry_path
              << ": unusable shared compression (" << why << "); computing it again\n";
  }
  if (!Compute(def, key, handle_signals, &e)) return std::nullopt;
  WriteEntry(out.entry_path, key, e);
  std::string why;
  if (!Restore(e, test, &why)) throw CommandError(out.entry_path + ": " + why);
  out.computed = true;
  out.wall_time_s = e.wall_time_s;
  out.timeseries = std::move(e.timeseries);
  return out;
}

std::string CompressionRecordYaml(const CompressionKey& key, const SharedCompression& c) {
  std::string y =
      "# The packing at the start of the first loading stage came from a shared compression\n"
      "# (docs/sweeps.md, \"Shared compressions\"): the results are those of the run done alone.\n";
  y += "key: " + key.hex + "\n";
  y += "entry: " + c.entry_path + "\n";
  y += "shared_stages: " + std::to_string(key.stages) + "\n";
  y += std::string("computed: ") + (c.computed ? "true" : "false") +
       "  # true: computed for this run; false: read from the cache\n";
  y += "wall_time_s: " + rio::FormatDouble(c.wall_time_s) +
       "  # the compression's own, counted in summary.yaml run.wall_time_s\n";
  return y;
}

}  // namespace app
