#include "exo/common/file_target.hpp"

#include <sys/stat.h>

#include <filesystem>

#include "exo/common/check.hpp"

namespace exo {

namespace fs = std::filesystem;

namespace {

std::string kindOf(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a named pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

std::string resolveWriteTarget(const std::string& path, const std::string& field) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || link.type() == fs::file_type::not_found) return path;  // a new file
  if (link.type() == fs::file_type::regular) return path;
  const std::string refused = "'" + path + "' is ";
  const std::string kept = ": it is not replaced; name a regular file, or '-' for standard output";
  if (link.type() != fs::file_type::symlink) throw InputError(field, refused + kindOf(link) + kept);
  const fs::path target = fs::canonical(path, ec);
  if (ec) throw InputError(field, refused + "a symbolic link that leads nowhere" + kept);
  const fs::file_status t = fs::status(target, ec);
  if (ec || t.type() != fs::file_type::regular)
    throw InputError(
        field, refused + "a symbolic link to " + kindOf(t) + " (" + target.string() + ")" + kept);
  return target.string();  // written through the link: the link stays, its file is replaced
}

bool isSameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ea);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && pa == pb;
}

}  // namespace exo
