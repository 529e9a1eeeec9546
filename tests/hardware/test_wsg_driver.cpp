// The WSG driver against a stand-in gripper process on loopback (wsg-peer): every command the
// project uses, the fast mode, and the driver's reaction to each way the gripper can misbehave —
// bad checksums, late or missing replies, dropped links, error statuses, wrong ids — and the
// host-side limits that keep non-finite or out-of-profile values off the wire.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "allocation_counter.hpp"
#include "build_paths.hpp"
#include "drivers/wsg/wsg_client.hpp"
#include "drivers/wsg/wsg_gripper.hpp"
#include "peer_process.hpp"

namespace handover::drivers::wsg {
namespace {

using handover::testing::eventually;
using handover::testing::PeerProcess;

PeerProcess startPeer(std::vector<std::string> arguments = {}) {
  return PeerProcess(handover::testing::buildWsgPeerBinary(), arguments);
}

WsgConnectionOptions loopback(std::uint16_t port, double replyTimeout = 2.0) {
  WsgConnectionOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.replyTimeout = replyTimeout;
  options.pendingTimeout = 30.0;
  return options;
}

struct PeerCounters {
  std::uint32_t requests = 0, nonFinite = 0, badChecksums = 0;
};

PeerCounters peerCounters(WsgConnection& connection) {
  WsgReply reply;
  WsgError error;
  PeerCounters counters;
  EXPECT_TRUE(connection.request(0xF1, {}, reply, error)) << error.message;
  readU32(reply.data, 0, counters.requests);
  readU32(reply.data, 4, counters.nonFinite);
  readU32(reply.data, 8, counters.badChecksums);
  return counters;
}

TEST(WsgDriver, EveryCommandRoundTripsWithTheGripper) {
  PeerProcess peer = startPeer({"--object-width", "50", "--object-stiffness", "2"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;

  ASSERT_TRUE(client.homing(HomingDirection::Positive, error)) << error.message;
  std::uint32_t state = 0;
  ASSERT_TRUE(client.systemState(state, error)) << error.message;
  EXPECT_NE(state & kStateReferenced, 0u);
  double width = 0.0;
  ASSERT_TRUE(client.openingWidth(width, error)) << error.message;
  EXPECT_NEAR(width, 0.110, 1e-4);

  ASSERT_TRUE(client.move(0.060, 0.1, false, error)) << error.message;
  ASSERT_TRUE(client.openingWidth(width, error)) << error.message;
  EXPECT_NEAR(width, 0.060, 1e-4);

  ASSERT_TRUE(client.setAcceleration(1.5, error)) << error.message;
  double acceleration = 0.0;
  ASSERT_TRUE(client.acceleration(acceleration, error)) << error.message;
  EXPECT_NEAR(acceleration, 1.5, 1e-6);
  ASSERT_TRUE(client.setForceLimit(20.0, error)) << error.message;
  double limit = 0.0;
  ASSERT_TRUE(client.forceLimit(limit, error)) << error.message;
  EXPECT_DOUBLE_EQ(limit, 20.0);

  // Grasp: the fingers close on the 50 mm object until the force limit holds them.
  ASSERT_TRUE(client.grasp(0.0, 0.05, error)) << error.message;
  double force = 0.0;
  ASSERT_TRUE(client.force(force, error)) << error.message;
  EXPECT_NEAR(force, 20.0, 0.5);
  std::uint8_t grasping = 0;
  ASSERT_TRUE(client.graspingState(grasping, error)) << error.message;
  ASSERT_TRUE(client.release(0.080, 0.1, error)) << error.message;
  ASSERT_TRUE(client.openingWidth(width, error)) << error.message;
  EXPECT_NEAR(width, 0.080, 1e-4);
  ASSERT_TRUE(client.stop(error)) << error.message;
  double speed = 1.0;
  ASSERT_TRUE(client.fingerSpeed(speed, error)) << error.message;
  EXPECT_DOUBLE_EQ(speed, 0.0);

  // Fast mode: a speed out, the state back.
  WsgFastState fast;
  ASSERT_TRUE(client.fastRead(fast, error)) << error.message;
  EXPECT_NEAR(fast.width, 0.080, 1e-4);
  ASSERT_TRUE(client.fastSetSpeed(-0.01, fast, error)) << error.message;
  EXPECT_NEAR(fast.speed, -0.01, 1e-6);
  EXPECT_NE(fast.systemState & kStateScriptRunning, 0u);
}

TEST(WsgDriver, AutomaticUpdatesAreKeptAsTheNewestValue) {
  PeerProcess peer = startPeer();
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  double width = 0.0;
  ASSERT_TRUE(client.openingWidth(width, error, AutoUpdate{true, false, 10})) << error.message;
  double streamed = -1.0;
  EXPECT_FALSE(client.latestOpeningWidth(streamed));
  ASSERT_TRUE(eventually([&] {
    WsgError pollError;
    EXPECT_TRUE(client.connection().poll(0.05, pollError)) << pollError.message;
    return client.latestOpeningWidth(streamed);
  }));
  EXPECT_NEAR(streamed, width, 1e-6);
  // A command while updates stream: its reply is still found among them.
  std::uint32_t state = 0;
  EXPECT_TRUE(client.systemState(state, error)) << error.message;
}

TEST(WsgDriver, AFastStopRefusesMotionUntilItIsAcknowledged) {
  PeerProcess peer = startPeer();
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  ASSERT_TRUE(client.fastStop(error)) << error.message;
  std::uint32_t state = 0;
  ASSERT_TRUE(client.systemState(state, error)) << error.message;
  EXPECT_NE(state & kStateFastStop, 0u);
  EXPECT_EQ(systemFaultText(state), "fast stop");
  EXPECT_FALSE(client.move(0.05, 0.05, false, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Status);
  EXPECT_EQ(error.status, static_cast<std::uint16_t>(Status::AccessDenied));
  EXPECT_NE(error.message.find("0x21 (move) answered E_ACCESS_DENIED"), std::string::npos)
      << error.message;
  ASSERT_TRUE(client.acknowledgeFastStop(error)) << error.message;
  EXPECT_TRUE(client.move(0.05, 0.05, false, error)) << error.message;
}

TEST(WsgDriver, AnErrorStatusIsNamedInTheMessage) {
  PeerProcess peer = startPeer({"--status", "0x25:18"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  EXPECT_FALSE(client.grasp(0.0, 0.05, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Status);
  EXPECT_EQ(error.status, 18);
  EXPECT_NE(error.message.find("0x25 (grasp) answered E_CMD_FAILED (the command failed)"),
            std::string::npos)
      << error.message;
  EXPECT_NE(error.message.find("127.0.0.1:" + std::to_string(peer.port())), std::string::npos);
  EXPECT_TRUE(client.connection().isConnected());  // an answer, not a broken link
}

TEST(WsgDriver, ABadChecksumIsReportedWithBothChecksums) {
  PeerProcess peer = startPeer({"--bad-checksum-after", "1"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  std::uint32_t state = 0;
  ASSERT_TRUE(client.systemState(state, error)) << error.message;
  EXPECT_FALSE(client.systemState(state, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Checksum);
  EXPECT_NE(error.message.find("packet 0x40 (system state) with 6 payload bytes has checksum 0x"),
            std::string::npos)
      << error.message;
  EXPECT_NE(error.message.find(", expected 0x"), std::string::npos) << error.message;
  EXPECT_EQ(client.connection().checksumErrors(), 1u);
}

TEST(WsgDriver, ALateReplyIsATimeoutAndAFreshLinkWorks) {
  PeerProcess peer = startPeer({"--delay-ms", "3000", "--delay-after", "1"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port(), 0.5), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  std::uint32_t state = 0;
  ASSERT_TRUE(client.systemState(state, error)) << error.message;
  EXPECT_FALSE(client.systemState(state, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Timeout);
  EXPECT_NE(error.message.find("no reply to 0x40 (system state) within 0.50 s"), std::string::npos)
      << error.message;
  EXPECT_FALSE(client.connection().isConnected());  // the late reply must not answer the next
  ASSERT_TRUE(client.connect(error)) << error.message;
  EXPECT_TRUE(client.systemState(state, error)) << error.message;
}

TEST(WsgDriver, ASilentGripperIsATimeout) {
  PeerProcess peer = startPeer({"--silent-after", "0"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port(), 0.3), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  WsgFastState fast;
  EXPECT_FALSE(client.fastRead(fast, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Timeout);
  EXPECT_NE(error.message.find("no reply to 0xB0 (fast-mode read)"), std::string::npos)
      << error.message;
}

TEST(WsgDriver, ADroppedConnectionIsReportedAndAReconnectWorks) {
  PeerProcess peer = startPeer({"--disconnect-after", "1"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  std::uint32_t state = 0;
  ASSERT_TRUE(client.systemState(state, error)) << error.message;
  EXPECT_FALSE(client.systemState(state, error));
  EXPECT_EQ(error.kind, WsgError::Kind::Disconnected);
  EXPECT_NE(error.message.find("the gripper closed the connection"), std::string::npos)
      << error.message;
  EXPECT_FALSE(client.connection().isConnected());
  ASSERT_TRUE(client.connect(error)) << error.message;
  EXPECT_TRUE(client.systemState(state, error)) << error.message;
}

TEST(WsgDriver, AReplyWithAnotherIdIsUnexpected) {
  PeerProcess peer = startPeer({"--wrong-id-after", "0"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  std::uint32_t state = 0;
  EXPECT_FALSE(client.systemState(state, error));
  EXPECT_EQ(error.kind, WsgError::Kind::UnexpectedReply);
  EXPECT_NE(error.message.find("reply 0x41 (grasping state) while waiting for 0x40 (system state)"),
            std::string::npos)
      << error.message;
}

TEST(WsgDriver, NonFiniteOrOutOfProfileValuesAreNeverSent) {
  PeerProcess peer = startPeer();
  ASSERT_NE(peer.port(), 0);
  WsgLimits limits;
  limits.maxWidth = 0.068;  // a WSG-32
  limits.maxSpeed = 0.2;
  limits.maxForce = 20.0;
  WsgClient client(loopback(peer.port()), limits);
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  EXPECT_FALSE(client.move(std::nan(""), 0.05, false, error));
  EXPECT_EQ(error.kind, WsgError::Kind::NotSent);
  EXPECT_NE(error.message.find("move width nan m not sent: allowed 0 to 0.068 m"),
            std::string::npos)
      << error.message;
  EXPECT_FALSE(client.move(0.09, 0.05, false, error));
  EXPECT_FALSE(client.grasp(0.02, 0.5, error));
  EXPECT_NE(error.message.find("grasp speed 0.5 m/s not sent: allowed 0 to 0.2 m/s"),
            std::string::npos)
      << error.message;
  EXPECT_FALSE(client.setForceLimit(25.0, error));
  EXPECT_NE(error.message.find("force limit 25 N not sent: allowed 0 to 20 N"), std::string::npos)
      << error.message;
  WsgFastState fast;
  EXPECT_FALSE(client.fastSetSpeed(std::numeric_limits<double>::infinity(), fast, error));
  EXPECT_FALSE(client.fastSetSpeed(-0.3, fast, error));
  const PeerCounters counters = peerCounters(client.connection());
  EXPECT_EQ(counters.requests, 1u);  // only the counters' own request reached the gripper
  EXPECT_EQ(counters.nonFinite, 0u);
}

TEST(WsgDriver, NoGripperAtTheAddressIsReportedByName) {
  std::uint16_t freePort = 0;
  {
    PeerProcess peer = startPeer();
    freePort = peer.port();
  }  // ended: nobody listens there now
  ASSERT_NE(freePort, 0);
  WsgConnectionOptions options = loopback(freePort);
  options.connectTimeout = 2.0;
  WsgClient client(options, WsgLimits{});
  WsgError error;
  EXPECT_FALSE(client.connect(error));
  EXPECT_EQ(error.kind, WsgError::Kind::ConnectFailed);
  EXPECT_NE(error.message.find("WSG at 127.0.0.1:" + std::to_string(freePort) + ": cannot connect"),
            std::string::npos)
      << error.message;
  std::uint32_t state = 0;
  EXPECT_FALSE(client.systemState(state, error));
  EXPECT_EQ(error.kind, WsgError::Kind::NotSent);
}

TEST(WsgDriver, WithoutTheFastModeScriptTheErrorSaysSo) {
  PeerProcess peer = startPeer({"--no-script"});
  ASSERT_NE(peer.port(), 0);
  WsgClient client(loopback(peer.port()), WsgLimits{});
  WsgError error;
  ASSERT_TRUE(client.connect(error)) << error.message;
  WsgFastState fast;
  EXPECT_FALSE(client.fastRead(fast, error));
  EXPECT_EQ(error.status, static_cast<std::uint16_t>(Status::CommandUnknown));
  EXPECT_NE(
      error.message.find("E_CMD_UNKNOWN (unknown command (is the fast-mode script running?))"),
      std::string::npos)
      << error.message;
}

// --- The gripper port: the 50 Hz fast-mode loop on its driver thread ---

WsgGripperOptions gripperOptions(std::uint16_t port) {
  WsgGripperOptions options;
  options.connection = loopback(port);
  options.replyTimeout = 1.0;  // generous: these tests run beside others on two cores
  options.reconnectInterval = 0.1;
  return options;
}

GripperCommand forceCommand(double reference) {
  GripperCommand command;
  command.kind = GripperCommand::Kind::Force;
  command.forceReference = reference;
  return command;
}

// The measured force stays within `tolerance` of `reference` for `holdSeconds` in a row.
bool settlesAt(WsgGripper& gripper, double reference, double tolerance, double holdSeconds) {
  auto since = std::chrono::steady_clock::now();
  return eventually([&] {
    const GripperState state = gripper.state();
    const auto now = std::chrono::steady_clock::now();
    if (state.status != DeviceStatus::Ok || std::abs(state.measuredForce - reference) > tolerance) {
      since = now;
      return false;
    }
    return std::chrono::duration<double>(now - since).count() >= holdSeconds;
  });
}

TEST(WsgGripperPort, TheHostForceLoopTracksTheGripReference) {
  PeerProcess peer = startPeer({"--object-width", "50", "--object-stiffness", "2"});
  ASSERT_NE(peer.port(), 0);
  WsgGripper gripper(gripperOptions(peer.port()));
  EXPECT_EQ(gripper.state().status, DeviceStatus::Disconnected);  // before the first exchange
  gripper.start();
  gripper.command(forceCommand(10.0));
  EXPECT_TRUE(settlesAt(gripper, 10.0, 0.5, 0.5)) << gripper.lastError();
  EXPECT_NEAR(gripper.state().width, 0.050 - 10.0 / 2000.0, 0.5e-3);  // 5 mm into the spring
  gripper.command(forceCommand(4.0));  // less grip: the fingers open a little
  EXPECT_TRUE(settlesAt(gripper, 4.0, 0.5, 0.5)) << gripper.lastError();
  GripperCommand open;
  open.kind = GripperCommand::Kind::Open;
  gripper.command(open);
  EXPECT_TRUE(eventually([&] { return gripper.state().width > 0.105; })) << gripper.lastError();
  EXPECT_EQ(gripper.errors(), 0u) << gripper.lastError();
  EXPECT_EQ(gripper.connections(), 1u);
}

TEST(WsgGripperPort, ANonFiniteReferenceHoldsTheFingersAndIsNeverSent) {
  PeerProcess peer = startPeer({"--object-width", "50", "--object-stiffness", "2"});
  ASSERT_NE(peer.port(), 0);
  WsgGripper gripper(gripperOptions(peer.port()));
  gripper.start();
  gripper.command(forceCommand(8.0));
  ASSERT_TRUE(settlesAt(gripper, 8.0, 0.5, 0.3)) << gripper.lastError();
  gripper.command(forceCommand(std::nan("")));
  ASSERT_TRUE(eventually([&] { return gripper.refusedCommands() >= 10; }));
  // Held: still the same grip, and no error — the peer answers a non-finite speed with
  // E_INVALID_PARAMETER, which would have made the state a fault.
  EXPECT_NEAR(gripper.state().measuredForce, 8.0, 0.6);
  EXPECT_EQ(gripper.state().status, DeviceStatus::Ok);
  EXPECT_EQ(gripper.errors(), 0u) << gripper.lastError();
}

TEST(WsgGripperPort, AnErrorStatusIsAFaultWithItsCode) {
  PeerProcess peer = startPeer({"--status", "0xB2:18"});
  ASSERT_NE(peer.port(), 0);
  WsgGripper gripper(gripperOptions(peer.port()));
  gripper.start();
  gripper.command(forceCommand(5.0));
  ASSERT_TRUE(eventually([&] { return gripper.state().status == DeviceStatus::Fault; }));
  EXPECT_EQ(gripper.state().faultCode, 18u);
  EXPECT_NE(gripper.lastError().find("0xB2 (fast-mode set speed) answered E_CMD_FAILED"),
            std::string::npos)
      << gripper.lastError();
}

TEST(WsgGripperPort, ALostLinkIsReportedAndTheDriverReconnects) {
  auto peer = std::make_unique<PeerProcess>(handover::testing::buildWsgPeerBinary(),
                                            std::vector<std::string>{});
  const std::uint16_t port = peer->port();
  ASSERT_NE(port, 0);
  WsgGripper gripper(gripperOptions(port));
  gripper.start();
  ASSERT_TRUE(eventually([&] { return gripper.state().status == DeviceStatus::Ok; }))
      << gripper.lastError();
  peer.reset();  // the gripper is gone
  ASSERT_TRUE(eventually([&] { return gripper.state().status == DeviceStatus::Disconnected; }));
  EXPECT_NE(gripper.lastError().find("WSG at 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << gripper.lastError();
  peer = std::make_unique<PeerProcess>(handover::testing::buildWsgPeerBinary(),
                                       std::vector<std::string>{"--port", std::to_string(port)});
  ASSERT_EQ(peer->port(), port);
  EXPECT_TRUE(eventually([&] { return gripper.state().status == DeviceStatus::Ok; }))
      << gripper.lastError();
  EXPECT_EQ(gripper.connections(), 2u);
}

TEST(WsgGripperPort, TheTicksSideNeitherAllocatesNorBlocks) {
  PeerProcess peer = startPeer();
  ASSERT_NE(peer.port(), 0);
  WsgGripper gripper(gripperOptions(peer.port()));
  gripper.start();
  ASSERT_TRUE(eventually([&] { return gripper.state().status == DeviceStatus::Ok; }));
  const long before = handover::testing::allocationCountOnThisThread();
  double sum = 0.0;
  for (int i = 0; i < 5000; ++i) {
    gripper.command(forceCommand(1.0 + (i % 3)));
    sum += gripper.state().width;
  }
  EXPECT_EQ(handover::testing::allocationCountOnThisThread(), before);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace handover::drivers::wsg
