// A small tmpfs mounted on a folder for one test: a disk that really fills up (ENOSPC) or
// really is read-only (EROFS), which root cannot write past either, unlike a chmod'ed folder.
// Mounting needs root and a mount namespace that allows it (CAP_SYS_ADMIN); where it is not
// permitted, ok() is false and error() says why, and the test skips.
#pragma once

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace sg::test {

class TmpfsMount {
 public:
  // Creates the folder and mounts a tmpfs of size_bytes on it.
  TmpfsMount(std::filesystem::path folder, std::size_t size_bytes)
      : folder_(std::move(folder)), options_("size=" + std::to_string(size_bytes)) {
    std::filesystem::create_directories(folder_);
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options_.c_str()) == 0)
      mounted_ = true;
    else
      error_ = std::string("cannot mount a tmpfs (needs root and permission to mount): ") +
               std::strerror(errno);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  // Lazy unmount: it goes even if a test left a file open on it.
  ~TmpfsMount() {
    if (mounted_) ::umount2(folder_.c_str(), MNT_DETACH);
  }

  bool ok() const { return mounted_; }
  const std::string& error() const { return error_; }
  const std::filesystem::path& folder() const { return folder_; }

  // Makes the mounted file system read-only; false (and error()) if that is refused.
  bool make_read_only() {
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV,
                options_.c_str()) == 0)
      return true;
    error_ = std::string("cannot remount the tmpfs read-only: ") + std::strerror(errno);
    return false;
  }

  // Writes a file of zeros until the file system is full; true if it stopped at ENOSPC.
  bool fill(const std::string& name) const {
    const std::string path = (folder_ / name).string();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const std::string block(4096, '\0');
    int error = 0;
    for (;;) {
      const ssize_t n = ::write(fd, block.data(), block.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error = errno;
        break;
      }
    }
    ::close(fd);
    return error == ENOSPC;
  }

 private:
  std::filesystem::path folder_;
  std::string options_;
  bool mounted_ = false;
  std::string error_;
};

}  // namespace sg::test
