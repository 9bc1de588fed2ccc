#include "keyframes/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sg {

namespace {

[[noreturn]] void throw_save_error(const std::string& path, int error, const char* detail = "") {
  throw std::runtime_error(path + ": cannot save: " + std::strerror(error) + detail);
}

// Owns the temporary file until it has been renamed into place: closes and deletes it when the
// save is abandoned half-way, whichever step failed.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path) : path_(std::move(path)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    created_ = fd_ >= 0;
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (created_ && !committed_) ::unlink(path_.c_str());
  }

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }

  // Closes the descriptor and returns close()'s result: it can report a failed write-back
  // (e.g. on NFS), which must fail the save.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }
  // The file has been renamed to its final path and must no longer be deleted.
  void commit() { committed_ = true; }

 private:
  std::string path_;
  int fd_ = -1;
  bool created_ = false;
  bool committed_ = false;
};

int write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

std::string directory_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  // The counter keeps two saves of the same path from one process (e.g. an autosave thread
  // and the user) from sharing a temporary; the pid does the same across processes.
  static std::atomic<unsigned long> counter{0};
  TemporaryFile temp(path + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter.fetch_add(1)));
  if (temp.fd() < 0) throw_save_error(path, errno);

  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode) &&
      ::fchmod(temp.fd(), existing.st_mode & 07777) != 0) {
    throw_save_error(path, errno);
  }
  if (write_all(temp.fd(), contents) != 0) throw_save_error(path, errno);
  if (::fsync(temp.fd()) != 0) throw_save_error(path, errno);
  if (temp.close() != 0) throw_save_error(path, errno);
  if (::rename(temp.path().c_str(), path.c_str()) != 0) throw_save_error(path, errno);
  temp.commit();

  // Without this the rename itself may be lost in a power cut even though the data is on disk.
  // From here on the new contents are in place, so a failure can only be reported, not undone.
  const int dir = ::open(directory_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0)
    throw_save_error(path, errno, " (the new contents are in place but not yet durable)");
  const int synced = ::fsync(dir);
  const int sync_error = errno;
  ::close(dir);
  // EINVAL: the file system does not support syncing directories; there is nothing more to do.
  if (synced != 0 && sync_error != EINVAL) {
    throw_save_error(path, sync_error, " (the new contents are in place but not yet durable)");
  }
}

}  // namespace sg
