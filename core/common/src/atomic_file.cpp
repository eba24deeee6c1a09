#include "exo/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "exo/common/file_target.hpp"

namespace exo {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(errno));
}

// Temporaries are ".NAME.tmp-XXXXXX" beside NAME. A writer holds an exclusive lock on its own
// while it writes; a lock that can be taken means the writer is gone (killed: the kernel drops
// its locks), so the file is stale and is removed (docs/decisions.md D-BAD-OUT-3).
void removeStaleTemporaries(const std::filesystem::path& dir, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() != prefix.size() + 6 || file.compare(0, prefix.size(), prefix) != 0) continue;
    std::error_code ec2;
    if (!entry.is_regular_file(ec2)) continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) ::unlink(entry.path().c_str());
    ::close(fd);
  }
}

// mkstemp and lock; retried when a cleaner removed the file between the two (it saw no lock).
int createLockedTemporary(std::string& tmpl_out, const std::string& tmpl, const std::string& path) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    tmpl_out = tmpl;
    const int fd = ::mkstemp(tmpl_out.data());
    if (fd < 0) fail("create a temporary file for", path);
    struct stat by_fd {};
    struct stat by_name {};
    if (::flock(fd, LOCK_EX) == 0 && ::fstat(fd, &by_fd) == 0 &&
        ::stat(tmpl_out.c_str(), &by_name) == 0 && by_fd.st_ino == by_name.st_ino &&
        by_fd.st_dev == by_name.st_dev)
      return fd;
    ::close(fd);
  }
  errno = EAGAIN;
  fail("lock a temporary file for", path);
}
}  // namespace

void writeFileAtomic(const std::string& requested, std::string_view content) {
  namespace fs = std::filesystem;
  // A device node or a FIFO is refused; a link to a regular file is written through.
  const std::string path = resolveWriteTarget(requested, "path");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  removeStaleTemporaries(dir, target.filename().string());
  std::string tmpl;
  int fd = createLockedTemporary(
      tmpl, (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string(), path);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int saved = errno;
      ::close(fd);
      ::unlink(tmpl.c_str());
      errno = saved;
      fail("write", path);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    int saved = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    errno = saved;
    fail("flush", path);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    int saved = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    errno = saved;
    fail("replace", path);
  }
  ::close(fd);  // the lock is held until the rename is done
  // Make the rename itself durable.
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {  // an ifstream opens it and reads "" (issue 9)
    errno = EISDIR;
    fail("read", path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("read", path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace exo
