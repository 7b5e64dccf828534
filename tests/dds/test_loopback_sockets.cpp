// The default transport profile keeps traffic on loopback: every UDP socket a Fast DDS participant
// opens is bound to 127.0.0.1 (read back from the kernel's socket table, /proc/net/udp). Cyclone
// 0.10 binds its receive sockets to 0.0.0.0 whatever the configuration (research §0), so for Cyclone
// only its sockets beyond those two are checked.
#include "typed_probe.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace sonoservo::test {
namespace {

std::set<std::string> ownSocketInodes() {
  std::set<std::string> inodes;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code error;
    const std::string target = std::filesystem::read_symlink(fd.path(), error).string();
    if (!error && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  return inodes;
}

/// inode -> local IPv4 address (hex as in /proc/net/udp, 0100007F = 127.0.0.1) of this process's UDP sockets.
std::map<std::string, std::string> ownUdpSockets() {
  const auto inodes = ownSocketInodes();
  std::ifstream table("/proc/net/udp");
  std::string line;
  std::getline(table, line);  // header
  std::map<std::string, std::string> sockets;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
    if (inodes.count(inode)) sockets[inode] = local.substr(0, local.find(':'));
  }
  return sockets;
}

/// Addresses of the UDP sockets opened since `before` (other tests of this process may hold some).
std::vector<std::string> newAddresses(const std::map<std::string, std::string>& before) {
  std::vector<std::string> addresses;
  for (const auto& [inode, address] : ownUdpSockets())
    if (!before.count(inode)) addresses.push_back(address);
  return addresses;
}

TEST(LoopbackProfile, FastDdsBindsEveryUdpSocketToLoopback) {
  const auto before = ownUdpSockets();
  auto transport = transportFor(runtime::Vendor::FastDds, testDomain(35), "loopback_check");
  auto writer = transport->createWriter("rt/probe/image", runtime::messageType<sensor_msgs::msg::dds_::Image_>(),
                                        runtime::qos::image());
  const auto addresses = newAddresses(before);
  ASSERT_FALSE(addresses.empty()) << "no new UDP socket found: cannot check";
  for (const auto& address : addresses) EXPECT_EQ(address, "0100007F") << "a Fast DDS socket is not on 127.0.0.1";
}

TEST(LoopbackProfile, CycloneBindsNothingElseOutsideLoopback) {
  const auto before = ownUdpSockets();
  auto transport = transportFor(runtime::Vendor::CycloneDds, testDomain(36), "loopback_check");
  auto writer = transport->createWriter("rt/probe/image", runtime::messageType<sensor_msgs::msg::dds_::Image_>(),
                                        runtime::qos::image());
  const auto addresses = newAddresses(before);  // a domain no other test of this binary uses: new sockets
  ASSERT_FALSE(addresses.empty()) << "no new UDP socket found: cannot check";
  int anyAddress = 0;
  for (const auto& address : addresses) {
    if (address == "00000000")
      ++anyAddress;
    else
      EXPECT_EQ(address, "0100007F");
  }
  // Cyclone 0.10 binds its unicast receive sockets to the wildcard address: two for the graph's
  // domain and, on the first Cyclone writer of a process, one for the runtime's private domain of
  // the sertype lookup (cyclone_sertype_probe.hpp: no peers, no multicast, it sends nothing).
  EXPECT_LE(anyAddress, 3) << "Cyclone opened more wildcard sockets than its 2 + 1 unicast receive sockets";
}

}  // namespace
}  // namespace sonoservo::test
