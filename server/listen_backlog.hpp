// The backlog of the server's listening socket. The HTTP library listens
// with a backlog of 5 connections (its CPPHTTPLIB_LISTEN_BACKLOG, fixed when
// the system's copy was built): a burst of more connections than that is
// left to the clients' SYN retries, a second and more each.
#pragma once

namespace satinflow::server {

// Finds this process's listening sockets on `port` among its descriptors
// and listens on them again with the system's largest backlog (Linux takes
// a new backlog for a socket that listens); returns how many it widened.
// Without /proc nothing changes.
int widen_listen_backlog(int port);

}  // namespace satinflow::server
