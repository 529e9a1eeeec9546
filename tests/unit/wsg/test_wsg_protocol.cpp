// The WSG protocol on its own (no sockets): checksum, framing, the streaming reader's
// resynchronisation and error messages, status names, payload fields, and the host-side force
// loop that turns a grip-force reference into finger speed.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/wsg/wsg_gripper.hpp"
#include "drivers/wsg/wsg_protocol.hpp"

namespace handover::drivers::wsg {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(WsgProtocol, ChecksumMatchesTheGrippersKnownValues) {
  // The preamble alone: 0x50F5, the value drivers start a reply's check from.
  const Bytes preamble{0xAA, 0xAA, 0xAA};
  EXPECT_EQ(checksum(preamble), 0x50F5);
  // Acknowledge fast stop ("ack"): checksum 0xB9DC, sent DC B9.
  const Bytes ack = encodePacket(0x24, Bytes{'a', 'c', 'k'});
  const Bytes expected{0xAA, 0xAA, 0xAA, 0x24, 0x03, 0x00, 'a', 'c', 'k', 0xDC, 0xB9};
  EXPECT_EQ(ack, expected);
  // Over a whole packet including its checksum the CRC is 0.
  EXPECT_EQ(checksum(ack), 0);
  // Split computation continues from the previous value.
  EXPECT_EQ(checksum(std::span(ack).subspan(3), checksum(std::span(ack).first(3))), 0);
}

TEST(WsgProtocol, TheReaderReassemblesPacketsFromAnyPieces) {
  Bytes stream{0x01, 0x02, 0xAA};  // noise before the first packet
  const Bytes first = encodePacket(0x43, Bytes{0x00, 0x00, 0x00, 0x00, 0x48, 0x42});
  const Bytes second = encodePacket(0x22, Bytes{0x00, 0x00});
  stream.insert(stream.end(), first.begin(), first.end());
  stream.insert(stream.end(), second.begin(), second.end());
  PacketReader reader;
  Packet packet;
  std::vector<Packet> packets;
  for (std::uint8_t byte : stream) {  // one byte at a time, as a slow link may deliver them
    reader.feed(std::span(&byte, 1));
    while (reader.next(packet) == PacketReader::Result::Packet) packets.push_back(packet);
  }
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0].id, 0x43);
  float width = 0.0F;
  ASSERT_TRUE(readFloat(packets[0].payload, 2, width));
  EXPECT_FLOAT_EQ(width, 50.0F);
  EXPECT_EQ(packets[1].id, 0x22);
  EXPECT_EQ(reader.skippedBytes(), 3u);
}

TEST(WsgProtocol, ABadChecksumDropsOnlyThatPacketAndSaysWhy) {
  Bytes corrupt = encodePacket(0x40, Bytes{0x00, 0x00, 0x01, 0x00, 0x00, 0x00});
  corrupt.back() ^= 0xFF;
  const Bytes good = encodePacket(0x41, Bytes{0x00, 0x00, 0x04});
  PacketReader reader;
  reader.feed(corrupt);
  reader.feed(good);
  Packet packet;
  EXPECT_EQ(reader.next(packet), PacketReader::Result::ChecksumError);
  EXPECT_NE(reader.lastError().find("packet 0x40 (system state) with 6 payload bytes has checksum"),
            std::string::npos)
      << reader.lastError();
  ASSERT_EQ(reader.next(packet), PacketReader::Result::Packet);
  EXPECT_EQ(packet.id, 0x41);
  EXPECT_EQ(reader.next(packet), PacketReader::Result::NeedMore);
}

TEST(WsgProtocol, AnOverlongLengthIsRefusedBeforeWaitingForIt) {
  const Bytes header{0xAA, 0xAA, 0xAA, 0x45, 0xFF, 0xFF};
  PacketReader reader;
  reader.feed(header);
  Packet packet;
  EXPECT_EQ(reader.next(packet), PacketReader::Result::LengthError);
  EXPECT_NE(reader.lastError().find("announces 65535 payload bytes (at most 1024 accepted)"),
            std::string::npos)
      << reader.lastError();
}

TEST(WsgProtocol, EveryStatusHasAName) {
  EXPECT_EQ(statusName(0), "E_SUCCESS");
  EXPECT_EQ(statusName(11), "E_CHECKSUM_ERROR");
  EXPECT_EQ(statusName(static_cast<std::uint16_t>(Status::CommandPending)), "E_CMD_PENDING");
  EXPECT_EQ(statusName(30), "E_FILE_EXISTS");
  EXPECT_EQ(statusName(31), "unknown status 0x001F");
  for (std::uint16_t code = 0; code < kStatusCount; ++code) {
    EXPECT_EQ(statusName(code).rfind("E_", 0), 0u) << code;
    EXPECT_GT(std::string(statusMeaning(code)).size(), 3u) << code;
  }
  EXPECT_EQ(commandText(0x25), "0x25 (grasp)");
  EXPECT_EQ(commandText(0x99), "0x99 (unknown command)");
  EXPECT_EQ(systemFaultText(kStateFastStop | kStatePowerFault | kStateMoving),
            "fast stop, power fault");
  EXPECT_EQ(systemFaultText(kStateReferenced), "");
}

TEST(WsgProtocol, PayloadFieldsAreLittleEndian) {
  Bytes out;
  appendU16(out, 0x1234);
  appendU32(out, 0xA1B2C3D4u);
  appendFloat(out, 1.0F);
  const Bytes expected{0x34, 0x12, 0xD4, 0xC3, 0xB2, 0xA1, 0x00, 0x00, 0x80, 0x3F};
  EXPECT_EQ(out, expected);
  std::uint32_t value = 0;
  EXPECT_TRUE(readU32(out, 2, value));
  EXPECT_EQ(value, 0xA1B2C3D4u);
  float number = 0.0F;
  EXPECT_FALSE(readFloat(out, 7, number));  // three bytes left: too short, untouched
  EXPECT_EQ(number, 0.0F);
}

// --- The host-side force loop (wsg_gripper.hpp) ---

WsgFastState touching(double force, double width = 0.05) {
  WsgFastState state;
  state.force = force;
  state.width = width;
  return state;
}

GripperCommand forceCommand(double reference) {
  GripperCommand command;
  command.kind = GripperCommand::Kind::Force;
  command.forceReference = reference;
  return command;
}

TEST(WsgForceLoop, ClosesAtTheApproachSpeedUntilTouchingThenProportionally) {
  const WsgGripperOptions options;
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(10.0), touching(0.0), options).speed,
                   -options.approachSpeed);
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(10.0), touching(6.0), options).speed,
                   -options.forceGain * 4.0);
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(4.0), touching(6.0), options).speed,
                   options.forceGain * 2.0);  // too much grip: open
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(6.0), touching(6.0), options).speed, 0.0);
}

TEST(WsgForceLoop, ReferenceAndSpeedStayWithinTheProfile) {
  WsgGripperOptions options;
  options.limits.maxForce = 20.0;
  options.limits.maxSpeed = 0.05;
  options.forceGain = 0.01;
  // 100 N asked: the loop aims at 20 N.
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(100.0), touching(19.0), options).speed, -0.01);
  // A large error: clamped to the profile's speed.
  EXPECT_DOUBLE_EQ(fingerSpeedFor(forceCommand(20.0), touching(1.0), options).speed, -0.05);
  GripperCommand fast;
  fast.kind = GripperCommand::Kind::Velocity;
  fast.fingerVelocity = 1.0;
  EXPECT_DOUBLE_EQ(fingerSpeedFor(fast, touching(0.0), options).speed, 0.05);
  // At the width limits the fingers do not push further.
  EXPECT_DOUBLE_EQ(fingerSpeedFor(fast, touching(0.0, options.limits.maxWidth), options).speed,
                   0.0);
  fast.fingerVelocity = -1.0;
  EXPECT_DOUBLE_EQ(fingerSpeedFor(fast, touching(0.0, 0.0), options).speed, 0.0);
}

TEST(WsgForceLoop, NonFiniteCommandsHoldAndAreFlagged) {
  const WsgGripperOptions options;
  const FingerSpeedDecision nan =
      fingerSpeedFor(forceCommand(std::nan("")), touching(5.0), options);
  EXPECT_TRUE(nan.refusedNonFinite);
  EXPECT_DOUBLE_EQ(nan.speed, 0.0);
  GripperCommand velocity;
  velocity.kind = GripperCommand::Kind::Velocity;
  velocity.fingerVelocity = -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(fingerSpeedFor(velocity, touching(5.0), options).refusedNonFinite);
  GripperCommand stop;
  EXPECT_DOUBLE_EQ(fingerSpeedFor(stop, touching(5.0), options).speed, 0.0);
  GripperCommand open;
  open.kind = GripperCommand::Kind::Open;
  EXPECT_DOUBLE_EQ(fingerSpeedFor(open, touching(5.0), options).speed, options.openSpeed);
}

}  // namespace
}  // namespace handover::drivers::wsg
