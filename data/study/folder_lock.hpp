#pragma once
// One run at a time in a run folder: a lock file, DIR/.suffosion.lock, holding the writing process's id,
// made with O_EXCL and removed when the run ends. A lock whose process is gone (a killed run) is taken over.
#include <string>

namespace suffosion::data {

class FolderLock {
 public:
  // SceneError when a live process holds the folder; IoError when the lock cannot be written.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string path_;
};

}  // namespace suffosion::data
