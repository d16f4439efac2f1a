#include "learning/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <ostream>
#include <system_error>

namespace skillseq::learning {
namespace fs = std::filesystem;
namespace {

std::string readAll(int fd) {
  std::string text;
  char buf[256];
  if (::lseek(fd, 0, SEEK_SET) < 0) return text;
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string hostName() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) return "unknown";
  return host;
}

/// "pid 123 on host h since 2026-12-20T10:00:00Z" from the file's "123 h 2026-12-20T10:00:00Z".
std::string describe(const std::string& content) {
  std::string pid, host, since;
  std::size_t a = content.find(' ');
  if (a == std::string::npos) return content.empty() ? "an unknown process" : content;
  std::size_t b = content.find(' ', a + 1);
  pid = content.substr(0, a);
  host = content.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
  if (b != std::string::npos) since = content.substr(b + 1);
  return "pid " + pid + " on host " + host + (since.empty() ? "" : " since " + since);
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);  // shown to people only, never in results
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

DirLock::DirLock(const std::string& dir, const std::string& name, bool wait, std::ostream* notes)
    : path_((fs::path(dir) / name).string()) {
  if (!fs::exists(dir)) dir_ = dir;
  for (;;) {
    fs::create_directories(dir);  // again after a holder that created it removed it empty
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ENOENT) continue;
    if (fd < 0) throw Error(path_ + ": cannot create the lock file: " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
      const int err = errno;
      const std::string holder = readAll(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) throw RunTakenError(dir + " is taken by " + describe(holder));
      if (err == EINTR) continue;
      throw Error(path_ + ": cannot lock: " + std::strerror(err));
    }
    // The holder we waited for removes the file before it unlocks: a lock on a
    // file no longer at `path_` guards nothing, so open the new one.
    struct stat held{}, now{};
    if (::fstat(fd, &held) != 0 || ::stat(path_.c_str(), &now) != 0 || held.st_ino != now.st_ino ||
        held.st_dev != now.st_dev) {
      ::close(fd);
      continue;
    }
    // A released lock leaves no file; content here is a holder that died holding it.
    const std::string stale = readAll(fd);
    if (!stale.empty() && notes)
      *notes << "lock: took over " << path_ << " from " << describe(stale) << " (that process is gone)" << std::endl;
    const std::string me = std::to_string(::getpid()) + " " + hostName() + " " + utcNow() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
      ::close(fd);
      throw Error(path_ + ": cannot write the lock file: " + std::strerror(errno));
    }
    fd_ = fd;
    return;
  }
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // before the unlock: a waiter then sees a new file (see the constructor)
  ::close(fd_);
  std::error_code ignored;  // fails, as it should, unless the directory is empty
  if (!dir_.empty()) fs::remove(dir_, ignored);
}

}  // namespace skillseq::learning
