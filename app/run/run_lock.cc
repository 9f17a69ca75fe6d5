#include "app/run/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

#include "app/io/command_error.h"

namespace app {

namespace {

// Lock files this process holds.
std::mutex g_held_mutex;
std::set<std::string>& Held() {
  static std::set<std::string> held;
  return held;
}

std::string ReadPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace

DirLock::DirLock(const std::string& dir) : DirLock(dir, kLockFileName, dir) {}

DirLock DirLock::ForFile(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
  return DirLock(dir, "." + p.filename().string() + ".ratchet.lock", path);
}

DirLock::DirLock(DirLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.path_.clear();
  other.fd_ = -1;
}

DirLock::DirLock(const std::string& dir, const std::string& lock_name, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(dir), ec);
  const std::string path = ((ec ? fs::path(dir) : canonical) / lock_name).string();
  {
    std::lock_guard<std::mutex> guard(g_held_mutex);
    if (Held().count(path)) return;  // re-entrant: path_ stays empty, the holder unlocks
  }
  // Open, lock, and check that the file locked is still the one at `path` (a releasing holder
  // unlinks it; whoever locked the unlinked file would otherwise hold a lock nobody sees).
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw CommandError(what + ": cannot create the lock file " + path + ": " +
                         std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = ReadPid(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw CommandError(what + " is in use by another ratchet process (pid " + holder + ")",
                           "wait for it to finish, or choose another output");
      }
      throw CommandError(what + ": cannot lock " + path + ": " + std::strerror(err));
    }
    struct stat by_fd {}, by_path {};
    if (::fstat(fd, &by_fd) == 0 && ::stat(path.c_str(), &by_path) == 0 &&
        by_fd.st_ino == by_path.st_ino && by_fd.st_dev == by_path.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
        // The pid is for messages only; the lock itself holds.
      }
      fd_ = fd;
      path_ = path;
      std::lock_guard<std::mutex> guard(g_held_mutex);
      Held().insert(path_);
      return;
    }
    ::close(fd);  // the file was replaced while we waited: try the new one
  }
  throw CommandError(what + ": cannot lock " + path + ": it keeps being replaced");
}

DirLock::~DirLock() {
  if (path_.empty()) return;  // a re-entrant use: the outer DirLock unlocks
  {
    std::lock_guard<std::mutex> guard(g_held_mutex);
    Held().erase(path_);
  }
  ::unlink(path_.c_str());  // while still locked, so nobody locks the removed file unseen
  ::close(fd_);
}

}  // namespace app
