// An advisory lock on an output directory (run, sweep or study directory) for the life of the
// process that writes it: flock(2) on DIR/.ratchet.lock, which holds the holder's pid. A second
// process asking for the same directory is refused at once, naming the holder:
//   ratchet: error: runs/a is in use by another ratchet process (pid 4711)
// The lock file is removed when the lock is released; a process killed with -9 leaves the file,
// but not the lock (the kernel drops it), so the next process takes it over.
//
// Within one process the lock is re-entrant: `simulate` holds its run directory and calls the
// fit, which asks for the same directory again.
#pragma once

#include <string>

namespace app {

// File name of the lock inside a locked directory.
inline constexpr char kLockFileName[] = ".ratchet.lock";

class DirLock {
 public:
  // Locks `dir` (which must exist). Throws CommandError naming the holder's pid when another
  // process holds it, or naming the reason when the lock file cannot be created.
  explicit DirLock(const std::string& dir);
  // Locks one output file that is read, changed and written back (a material file that
  // `calibrate` adds a model to): the lock file is DIR/.NAME.ratchet.lock beside it.
  static DirLock ForFile(const std::string& path);
  DirLock(DirLock&& other) noexcept;
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  DirLock(const std::string& dir, const std::string& lock_name, const std::string& what);
  std::string path_;  // the lock file; empty when this process held the lock already
  int fd_ = -1;
};

}  // namespace app
