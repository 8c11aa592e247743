# SPDX-License-Identifier: MIT
# The UDP transport: Boost.Asio sockets with timeouts and peer locking. Knows no protocol.
rc2d_library(udp SOURCES udp_client.cpp PUBLIC_LINK Boost::boost Threads::Threads)
