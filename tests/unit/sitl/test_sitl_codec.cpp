// Tests of the protocol codec (uavdyn/sitl/servo_packet.hpp, json_reply.hpp) and the channel map
// (channel_map.hpp) against the protocol's documentation (ArduPilot,
// libraries/SITL/examples/JSON/readme.md): packets assembled byte by byte here, little-endian.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "config_error.hpp"
#include "uavdyn/math/types.hpp"
#include "uavdyn/sitl/channel_map.hpp"
#include "uavdyn/sitl/json_reply.hpp"
#include "uavdyn/sitl/servo_packet.hpp"

namespace uavdyn {
namespace {

/// The documented layout, written out by hand.
std::vector<std::uint8_t> packet_bytes(std::uint16_t magic, std::uint16_t rate, std::uint32_t count, int channels) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(magic & 0xff), static_cast<std::uint8_t>(magic >> 8),
                                 static_cast<std::uint8_t>(rate & 0xff), static_cast<std::uint8_t>(rate >> 8),
                                 static_cast<std::uint8_t>(count & 0xff), static_cast<std::uint8_t>((count >> 8) & 0xff),
                                 static_cast<std::uint8_t>((count >> 16) & 0xff),
                                 static_cast<std::uint8_t>(count >> 24)};
  for (int i = 0; i < channels; ++i) {
    const int pwm = 1000 + 10 * i;
    b.push_back(static_cast<std::uint8_t>(pwm & 0xff));
    b.push_back(static_cast<std::uint8_t>(pwm >> 8));
  }
  return b;
}

TEST(ServoPacket, ReadsTheSixteenAndThirtyTwoChannelPackets) {
  for (const auto& [magic, channels] : {std::pair<std::uint16_t, int>{18458, 16}, {29569, 32}}) {
    const std::vector<std::uint8_t> b = packet_bytes(magic, 400, 0x01020304u, channels);
    EXPECT_EQ(b.size(), channels == 16 ? 40u : 72u);
    ServoPacket p;
    ASSERT_EQ(parse_servo_packet(b.data(), b.size(), p), ServoPacketError::none);
    EXPECT_EQ(p.frame_rate, 400);
    EXPECT_EQ(p.frame_count, 0x01020304u);
    EXPECT_EQ(p.channel_count, channels);
    for (int i = 0; i < 32; ++i) {
      EXPECT_EQ(p.pwm[static_cast<std::size_t>(i)], i < channels ? 1000 + 10 * i : 0) << i;
    }
    // And back: the encoder writes the same bytes.
    std::uint8_t out[ServoPacket::kSize32];
    ASSERT_EQ(write_servo_packet(p, out), b.size());
    EXPECT_EQ(std::vector<std::uint8_t>(out, out + b.size()), b);
  }
}

TEST(ServoPacket, RejectsWrongMagicSizeAndRate) {
  ServoPacket p;
  std::vector<std::uint8_t> b = packet_bytes(18458, 400, 7, 16);
  EXPECT_EQ(parse_servo_packet(b.data(), 39, p), ServoPacketError::bad_size);
  b.push_back(0);
  EXPECT_EQ(parse_servo_packet(b.data(), b.size(), p), ServoPacketError::bad_size);
  const std::vector<std::uint8_t> as32 = packet_bytes(29569, 400, 7, 16);  // 32-channel magic, 40 bytes
  EXPECT_EQ(parse_servo_packet(as32.data(), as32.size(), p), ServoPacketError::bad_size);
  const std::vector<std::uint8_t> other = packet_bytes(18459, 400, 7, 16);
  EXPECT_EQ(parse_servo_packet(other.data(), other.size(), p), ServoPacketError::bad_magic);
  const std::vector<std::uint8_t> swapped = packet_bytes(0x1A48, 400, 7, 16);  // big-endian magic
  EXPECT_EQ(parse_servo_packet(swapped.data(), swapped.size(), p), ServoPacketError::bad_magic);
  EXPECT_EQ(parse_servo_packet(b.data(), 1, p), ServoPacketError::bad_magic);
  EXPECT_EQ(parse_servo_packet(nullptr, 0, p), ServoPacketError::bad_magic);
  const std::vector<std::uint8_t> zero_rate = packet_bytes(18458, 0, 7, 16);
  EXPECT_EQ(parse_servo_packet(zero_rate.data(), zero_rate.size(), p), ServoPacketError::bad_frame_rate);
  // Garbage of every length up to 80 bytes: never a crash, a packet only at 40 bytes with the magic.
  std::vector<std::uint8_t> junk(80);
  for (std::size_t i = 0; i < junk.size(); ++i) {
    junk[i] = static_cast<std::uint8_t>(i * 37 + 11);
  }
  for (std::size_t n = 0; n <= junk.size(); ++n) {
    EXPECT_NE(parse_servo_packet(junk.data(), n, p), ServoPacketError::none) << n;
  }
  EXPECT_STREQ(to_string(ServoPacketError::bad_magic), "wrong magic");
}

TEST(SitlReply, IsOneJsonLineWithTheDocumentedFields) {
  SitlReplyState s;
  s.t = 0.015625;
  s.gyro_B = Vec3(0.1, -0.2, 0.3);
  s.accel_B = Vec3(0.5, 0.0, -9.81);
  s.p_NoBo_N = Vec3(100.25, -3.5, -300.0);
  s.v_NB_N = Vec3(25.0, 0.125, -0.5);
  s.q_NB_wxyz = Vec4(0.5, 0.5, -0.5, 0.5);
  s.airspeed = 24.75;
  char buf[kSitlReplyMaxSize];
  test::start_counting_allocations();
  const std::size_t n = format_sitl_reply(s, buf, sizeof(buf));
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  ASSERT_GT(n, 2u);
  const std::string line(buf, n);
  EXPECT_EQ(line.front(), '\n');  // the readme: preceded and terminated by a newline
  EXPECT_EQ(line.back(), '\n');
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j["timestamp"].get<double>(), 0.015625);
  EXPECT_EQ(j["imu"]["gyro"], (std::vector<double>{0.1, -0.2, 0.3}));  // shortest round trip: exact
  EXPECT_EQ(j["imu"]["accel_body"], (std::vector<double>{0.5, 0.0, -9.81}));
  EXPECT_EQ(j["position"], (std::vector<double>{100.25, -3.5, -300.0}));
  EXPECT_EQ(j["velocity"], (std::vector<double>{25.0, 0.125, -0.5}));
  EXPECT_EQ(j["quaternion"], (std::vector<double>{0.5, 0.5, -0.5, 0.5}));
  EXPECT_EQ(j["airspeed"].get<double>(), 24.75);
  // Non-finite values become null (JSON has no NaN); a short buffer writes nothing.
  s.airspeed = std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = format_sitl_reply(s, buf, sizeof(buf));
  EXPECT_TRUE(nlohmann::json::parse(std::string(buf, m))["airspeed"].is_null());
  EXPECT_EQ(format_sitl_reply(s, buf, 20), 0u);
}

/// The 18 numbers of a reply in its order, each as the text the reply carries for it.
std::vector<std::string> reply_numbers(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : line) {
    const bool starts = (c >= '0' && c <= '9') || c == '-';  // a number starts so; a field name never
    if (starts || (!cur.empty() && (c == '.' || c == 'e' || c == '+'))) {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  return out;
}

TEST(SitlReply, NumbersAreTheShortestRoundTripTextOfEveryDouble) {
  // Random bit patterns (every exponent, subnormals, both signs): each number reads back to the
  // same double (glibc's strtod, correctly rounded) and is the text of fmt::format("{}", v) (the
  // shortest round-trip form, Dragonbox), which the reply wrote at run time before its format was
  // compiled (issue #19): the replies are unchanged bit for bit.
  std::mt19937_64 rng(19);
  char buf[kSitlReplyMaxSize];
  for (int trial = 0; trial < 5000; ++trial) {
    double v[17];
    for (double& x : v) {
      do {
        const std::uint64_t bits = rng();
        std::memcpy(&x, &bits, sizeof(x));
      } while (!std::isfinite(x));
    }
    if (trial % 4 == 0) {  // short decimals and integers too, as a flight's numbers are
      for (double& x : v) {
        x = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 64.0;
      }
    }
    SitlReplyState s;
    s.t = v[0];
    s.gyro_B = Vec3(v[1], v[2], v[3]);
    s.accel_B = Vec3(v[4], v[5], v[6]);
    s.p_NoBo_N = Vec3(v[7], v[8], v[9]);
    s.v_NB_N = Vec3(v[10], v[11], v[12]);
    s.q_NB_wxyz = Vec4(v[13], v[14], v[15], v[16]);
    s.airspeed = v[0] * 0.5;
    const double order[17] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8],
                              v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16]};
    const std::size_t n = format_sitl_reply(s, buf, sizeof(buf));
    ASSERT_GT(n, 0u);
    const std::vector<std::string> texts = reply_numbers(std::string(buf, n));
    ASSERT_EQ(texts.size(), 18u);
    for (std::size_t i = 0; i < 18; ++i) {
      const double want = i < 17 ? order[i] : s.airspeed;
      ASSERT_EQ(std::strtod(texts[i].c_str(), nullptr), want) << texts[i];
      ASSERT_EQ(texts[i], fmt::format("{}", want));
    }
  }
}

TEST(SitlReply, TheLongestNumbersFitTheDocumentedSize) {
  // 24 characters each, the longest shortest-round-trip text of a double.
  SitlReplyState s;
  const double x = -2.2250738585072014e-308;
  s.t = s.airspeed = x;
  s.gyro_B = s.accel_B = s.p_NoBo_N = s.v_NB_N = Vec3(x, x, x);
  s.q_NB_wxyz = Vec4(x, x, x, x);
  char buf[kSitlReplyMaxSize];
  const std::size_t n = format_sitl_reply(s, buf, sizeof(buf));
  const std::string X = "-2.2250738585072014e-308", v3 = "[" + X + "," + X + "," + X + "]";
  const std::string want = "\n{\"timestamp\":" + X + ",\"imu\":{\"gyro\":" + v3 + ",\"accel_body\":" + v3 +
                           "},\"position\":" + v3 + ",\"velocity\":" + v3 + ",\"quaternion\":[" + X + "," + X +
                           "," + X + "," + X + "],\"airspeed\":" + X + "}\n";
  EXPECT_EQ(std::string(buf, n), want);
  EXPECT_LE(want.size(), kSitlReplyMaxSize);
  EXPECT_EQ(format_sitl_reply(s, buf, n), n);      // exactly enough room
  EXPECT_EQ(format_sitl_reply(s, buf, n - 1), 0u);  // one short: nothing
}

SitlParams conventional_map() {
  SitlParams m;
  SitlChannelParams a;
  a.channel = 1;
  a.control = SitlControl::aileron;
  a.max_deflection = 20.0 * kRadPerDeg;
  SitlChannelParams e = a;
  e.channel = 2;
  e.control = SitlControl::elevator;
  e.reversed = true;
  e.pwm_trim = 1400;
  SitlChannelParams t;
  t.channel = 3;
  t.control = SitlControl::throttle;
  t.pwm_min = 1100;
  t.pwm_max = 1900;
  m.channels = {a, e, t};
  return m;
}

TEST(SitlChannelMap, PwmToCommandsWithTrimRangeAndReversal) {
  const SitlParams m = conventional_map();
  m.validate();
  ServoPacket p;
  p.channel_count = 16;
  p.frame_rate = 50;
  p.pwm[0] = 1750;  // aileron: (1750 - 1500) / 500 = 0.5 of 20 deg
  p.pwm[1] = 1200;  // elevator, trim 1400: (1200 - 1400) / (1400 - 1000) = -0.5, reversed: +0.5
  p.pwm[2] = 1300;  // throttle: (1300 - 1100) / 800 = 0.25
  Controls base;
  base.rudder = 0.01;  // unmapped: kept
  const Controls u = calc_sitl_controls(m, p, base);
  EXPECT_DOUBLE_EQ(u.aileron, 10.0 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(u.elevator, 10.0 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(u.throttle, 0.25);
  EXPECT_EQ(u.rudder, 0.01);
  // Beyond the range: clamped to +-max and [0, 1].
  p.pwm[0] = 2500;
  p.pwm[1] = 0;
  p.pwm[2] = 900;
  const Controls c = calc_sitl_controls(m, p, base);
  EXPECT_DOUBLE_EQ(c.aileron, 20.0 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(c.elevator, 20.0 * kRadPerDeg);
  EXPECT_EQ(c.throttle, 0.0);
}

TEST(SitlChannelMap, ValidationNamesTheField) {
  using test::config_error_of;
  SitlParams m = conventional_map();
  m.channels[0].channel = 33;
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.channels[0].channel = 33: must be a servo output 1 to 32");
  m = conventional_map();
  m.channels[1].channel = 1;
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.channels[1].channel = 1: already mapped by channels[0]");
  m = conventional_map();
  m.channels[1].control = SitlControl::aileron;
  EXPECT_EQ(config_error_of([&] { m.validate(); }),
            "sitl.channels[1].control = aileron: already driven by channels[0] (mixing belongs to the autopilot or "
            "the airframe's mixer)");
  m = conventional_map();
  m.channels[0].pwm_trim = 2000;
  EXPECT_EQ(config_error_of([&] { m.validate(); }),
            "sitl.channels[0].pwm_trim = 2000: must be inside (pwm_min, pwm_max) = (1000, 2000)");
  m = conventional_map();
  m.channels[2].pwm_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.channels[2].pwm_max = nan: must be finite and in [0, 65535] us");
  m = conventional_map();
  m.channels[0].max_deflection = 0.0;
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.channels[0].max_deg = 0: must be finite and in (0, 90] deg");
  m = conventional_map();
  m.channels.clear();
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.channels: empty: must map at least one servo output");
  m = conventional_map();
  m.pause_after = -1;
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.pause_after_s = -1: must be finite and > 0");
  m = conventional_map();
  m.max_step = 1;
  EXPECT_EQ(config_error_of([&] { m.validate(); }), "sitl.max_step_s = 1: must be finite and in [1e-06, 0.1] s");
}

}  // namespace
}  // namespace uavdyn
