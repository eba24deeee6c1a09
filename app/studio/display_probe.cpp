#include "display_probe.hpp"

#include <QByteArray>
#include <QtGlobal>
#include <cstddef>
#include <cstring>
#include <string>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace exo::studio {

namespace {
// Whether a local X server answers at `display` (":N" or ":N.S"): its Unix socket, in the
// file system or the abstract namespace (Xvfb listens on both).
bool localXServerAnswers(const std::string& display) {
  const std::string number = display.substr(1, display.find('.') - 1);
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return true;
  const std::string path = "/tmp/.X11-unix/X" + number;
  for (const bool abstract : {false, true}) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0) return true;  // cannot tell: let Qt try
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    const std::size_t offset = abstract ? 1 : 0;  // abstract: a leading NUL byte
    std::memcpy(addr.sun_path + offset, path.c_str(), path.size());
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + offset + path.size());
    const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), len) == 0;
    ::close(fd);
    if (ok) return true;
  }
  return false;
}
}  // namespace

bool displayReachable() {
  if (!qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) return true;
  const std::string display = qgetenv("DISPLAY").toStdString();
  if (display.empty()) return false;
  return display[0] != ':' || localXServerAnswers(display);
}

}  // namespace exo::studio
