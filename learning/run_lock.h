// One run, one process: an exclusive lock on a run directory, taken before a
// run is started, resumed or judged finished. Every way a run starts takes it
// (`skillseq train` and so compare's children and sweep job lines, Python's
// skillseq.train), so two schedulers, or a scheduler and a user, can never
// train one run at once.
#pragma once

#include <string>

#include "world/error.h"

namespace skillseq::learning {

/// Another live process holds the lock; what() names the directory and the
/// holder ("pid 123 on host h since 2026-12-20T10:00:00Z").
struct RunTakenError : Error {
  using Error::Error;
};

/// DIR/NAME held with flock(2) for the object's lifetime; the file holds the
/// holder's "pid host start" while held and is removed on release. The kernel
/// drops the lock when its holder dies, so a lock left by a killed process is
/// simply taken over, with a note naming the dead holder.
class DirLock {
 public:
  /// Creates DIR if needed and takes DIR/NAME; a DIR it created and that is
  /// empty on release is removed again (a run refused before writing
  /// anything leaves nothing behind). wait=false: throws RunTakenError
  /// if it is held; wait=true: blocks until it is free. `notes` (may be null)
  /// gets one line when a dead holder's lock is taken over.
  /// @throws Error if the file cannot be created or locked.
  DirLock(const std::string& dir, const std::string& name, bool wait, std::ostream* notes);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string dir_;       ///< DIR, when this lock created it.
  int fd_{-1};
};

/// The lock of a training run: DIR/run.lock.
inline constexpr const char* kRunLockName = "run.lock";

/// The exit code of `skillseq train` for a run another process holds (EX_TEMPFAIL):
/// compare and sweep job lines skip such a run instead of failing.
inline constexpr int kRunTakenExitCode = 75;

}  // namespace skillseq::learning
