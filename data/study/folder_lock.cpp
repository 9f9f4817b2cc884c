#include "data/study/folder_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "solver/core/error.hpp"

namespace suffosion::data {

namespace {
bool process_alive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM); }
}  // namespace

FolderLock::FolderLock(const std::string& dir) : path_((std::filesystem::path(dir) / ".suffosion.lock").string()) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(long(::getpid())) + "\n";
      const bool written = ::write(fd, pid.data(), pid.size()) == ssize_t(pid.size());
      ::close(fd);
      if (!written) {
        std::remove(path_.c_str());
        throw IoError(path_, "cannot write the folder's lock", "check the folder is writable and has room");
      }
      return;
    }
    if (errno != EEXIST) throw IoError(path_, "cannot make the folder's lock", "check the folder is writable");
    long holder = 0;
    std::ifstream(path_) >> holder;
    if (process_alive(holder))
      throw SceneError(dir, "another run (process " + std::to_string(holder) + ") is writing this folder",
                       "wait for it to end, or give another --out");
    std::remove(path_.c_str());  // its process is gone: a killed run's lock
  }
  throw IoError(path_, "the folder's lock keeps coming back", "check that no other program writes this folder");
}

FolderLock::~FolderLock() { std::remove(path_.c_str()); }

}  // namespace suffosion::data
