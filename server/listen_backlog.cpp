#include "listen_backlog.hpp"

#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace satinflow::server {

int widen_listen_backlog(int port) {
    int widened = 0;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
        const std::string name = entry.path().filename().string();
        char* end = nullptr;
        const long fd = std::strtol(name.c_str(), &end, 10);
        if (end == name.c_str() || *end != '\0') continue;
        int accepting = 0;
        socklen_t length = sizeof accepting;
        if (::getsockopt(int(fd), SOL_SOCKET, SO_ACCEPTCONN, &accepting, &length) != 0 || !accepting) continue;
        sockaddr_storage address{};
        length = sizeof address;
        if (::getsockname(int(fd), reinterpret_cast<sockaddr*>(&address), &length) != 0) continue;
        int bound = -1;
        if (address.ss_family == AF_INET) bound = ntohs(reinterpret_cast<const sockaddr_in&>(address).sin_port);
        if (address.ss_family == AF_INET6) bound = ntohs(reinterpret_cast<const sockaddr_in6&>(address).sin6_port);
        if (bound == port && ::listen(int(fd), SOMAXCONN) == 0) ++widened;
    }
    return widened;
}

}  // namespace satinflow::server
