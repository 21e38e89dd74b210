// uavdyn sitl SCENARIO.yaml: serves ArduPilot's JSON SITL protocol on UDP (docs/sitl.md): servo
// packets in, one physics frame each (lockstep) or against the wall clock (--realtime), JSON
// replies out. The protocol, the frame rules and the physics are the library's SitlBridge
// (uavdyn/sitl/sitl_bridge.hpp); this file owns the socket, the clock, the log and the messages.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <memory>
#include <signal.h>
#include <string>
#include <vector>

#include "commands.hpp"
#include "stop_signals.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/io/csv_log.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/stepper.hpp"
#include "uavdyn/sitl/sitl_bridge.hpp"

namespace uavdyn::cli {

namespace {

struct SitlOptions {
  std::string scenario;
  std::string output;
  std::string bind = "127.0.0.1";
  int port = 9002;
  bool realtime = false;
  bool lockstep = false;
  long max_frames = 0;     ///< 0: no limit
  double idle_exit = 0.0;  ///< 0: never
  bool quiet = false;
};

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/// A UDP socket, closed on exit.
struct Socket {
  int fd = -1;
  ~Socket() {
    if (fd >= 0) {
      ::close(fd);
    }
  }
};

/// The PWM columns of the log: pwm_1_us .. pwm_16_us, or .. pwm_32_us when the channel map uses an
/// output above 16 (a 32-channel autopilot setup; channels beyond a packet's count log 0). Decided
/// from the map, not from the packets, because the header is written before the first packet.
int pwm_log_columns(const SitlParams& map) {
  for (const SitlChannelParams& c : map.channels) {
    if (c.channel > 16) {
      return ServoPacket::kMaxChannels;
    }
  }
  return 16;
}

int run_sitl(const SitlOptions& opt) {
  const StopSignals signals;
  const Scenario scenario = load_scenario(opt.scenario);
  if (!scenario.sitl) {
    std::fprintf(stderr, "error: %s has no sitl section (the channel map: docs/sitl.md)\n", opt.scenario.c_str());
    return 2;
  }
  const ScenarioFlight flight(scenario);
  const Model& model = flight.model();
  const Controls base = flight.start().trim ? flight.start().trim->controls : flight.start().controls.base;
  const StepperSettings ss = StepperSettings::from(scenario.simulation);
  StepCoreSettings core;
  core.stop_at_ground = ss.stop_at_ground;
  core.ground_height = ss.ground_height;
  core.seed = ss.seed;
  const SensorSuiteParams* sensors = scenario.loop.sensors ? &*scenario.loop.sensors : nullptr;
  SitlBridge bridge(model, flight.start().state, *scenario.sitl, core, base, sensors,
                    ScenarioFlight::sensor_seed(scenario.simulation.seed));

  const std::string out_path = opt.output.empty() ? scenario.output_file : opt.output;
  std::vector<std::string> columns = log_column_names(model);
  const std::size_t n_model = columns.size();
  columns.push_back("frame_count");
  const int pwm_columns = pwm_log_columns(*scenario.sitl);
  for (int i = 1; i <= pwm_columns; ++i) {
    columns.push_back(fmt::format("pwm_{}_us", i));
  }
  std::unique_ptr<CsvLogWriter> writer;
  if (!out_path.empty()) {
    writer = std::make_unique<CsvLogWriter>(out_path, columns, scenario.input_files);
  }
  std::vector<double> row(columns.size());
  const auto write_row = [&] {
    if (!writer) {
      return;
    }
    fill_log_row(model, bridge.core().flight_condition(), bridge.core().x(), row.data());
    row[n_model] = static_cast<double>(bridge.packet().frame_count);
    for (int i = 0; i < pwm_columns; ++i) {
      row[n_model + 1 + static_cast<std::size_t>(i)] = bridge.packet().pwm[static_cast<std::size_t>(i)];
    }
    writer->write_row(row.data());
  };
  write_row();  // the initial condition, as uavdyn sim logs t = 0

  Socket sock;
  sock.fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(opt.port));
  if (sock.fd < 0 || ::inet_pton(AF_INET, opt.bind.c_str(), &addr.sin_addr) != 1 ||
      ::bind(sock.fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    std::fprintf(stderr, "error: cannot listen on UDP %s:%d: %s\n", opt.bind.c_str(), opt.port, std::strerror(errno));
    return 1;
  }
  const timeval receive_timeout{0, 100000};  // 100 ms: the loop's look at the signals and the idle time
  ::setsockopt(sock.fd, SOL_SOCKET, SO_RCVTIMEO, &receive_timeout, sizeof(receive_timeout));
  socklen_t alen = sizeof(addr);
  ::getsockname(sock.fd, reinterpret_cast<sockaddr*>(&addr), &alen);
  std::fprintf(stderr, "sitl: listening on UDP %s:%d (%s)\n", opt.bind.c_str(), ntohs(addr.sin_port),
               opt.realtime ? "real time" : "lockstep");
  std::fflush(stderr);

  const double pause_after = scenario.sitl->pause_after;
  const Clock::time_point wall0 = Clock::now();
  Clock::time_point last_packet = wall0, last_warning = wall0 - std::chrono::seconds(10), last_lag_report = wall0;
  bool paused = true;  // until the first packet
  bool connected = false;
  double clock = 0.0;  // real time: wall seconds with packets flowing (pauses left out)
  double max_lag = 0.0;
  long malformed_unreported = 0;
  bool stop_reported = false;
  std::uint8_t buf[2048];
  std::string end_reason = "completed", end_message;
  while (true) {
    if (g_stop_request.load()) {
      end_reason = "interrupted";
      end_message = "stopped by a signal";
      break;
    }
    // One blocking receive with a 100 ms timeout (SO_RCVTIMEO): one system call per datagram
    // instead of poll + recvfrom (issue #19: the bridge's throughput in lockstep).
    sockaddr_in from{};
    socklen_t flen = sizeof(from);
    const ssize_t n = ::recvfrom(sock.fd, buf, sizeof(buf), 0, reinterpret_cast<sockaddr*>(&from), &flen);
    const Clock::time_point now = Clock::now();
    if (n < 0) {  // the timeout (EAGAIN), a signal (EINTR) or an error: look at the clock and the signals
      const double idle = seconds(now - last_packet);
      if (connected && !paused && idle > pause_after) {
        paused = true;
        if (!opt.quiet) {
          std::fprintf(stderr, "sitl: no packet for %.1f s: physics paused at t = %.4f s\n", idle, bridge.core().t());
        }
      }
      if (opt.idle_exit > 0.0 && idle > opt.idle_exit) {
        end_message = fmt::format("no packet for {} s", opt.idle_exit);
        break;
      }
      continue;
    }
    const double gap = seconds(now - last_packet);
    last_packet = now;
    double target = 0.0;
    if (opt.realtime) {
      if (!paused) {
        clock += gap;
      }
      target = clock;
    }
    const SitlFrameResult r =
        bridge.on_datagram(buf, static_cast<std::size_t>(n), opt.realtime ? &target : nullptr);
    if (r.kind == SitlFrameKind::malformed) {
      ++malformed_unreported;
      if (seconds(now - last_warning) >= 1.0) {  // at most one warning a second
        std::fprintf(stderr, "sitl: warning: ignored %ld malformed datagram(s) (last: %zd bytes, %s)\n",
                     malformed_unreported, n,
                     r.step_too_long ? "frame rate below 1 / max_step_s" : to_string(r.error));
        malformed_unreported = 0;
        last_warning = now;
      }
      continue;
    }
    if (paused && !opt.quiet) {
      std::fprintf(stderr, "sitl: %s from %s:%d at t = %.4f s\n", connected ? "resumed" : "connected",
                   inet_ntoa(from.sin_addr), ntohs(from.sin_port), bridge.core().t());
    }
    connected = true;
    paused = false;
    if (r.kind == SitlFrameKind::restart && !opt.quiet) {
      std::fprintf(stderr, "sitl: frame count went back to %u: the autopilot restarted; vehicle reset\n",
                   bridge.packet().frame_count);
    }
    if (bridge.reply_size() > 0) {
      ::sendto(sock.fd, bridge.reply(), bridge.reply_size(), 0, reinterpret_cast<const sockaddr*>(&from), flen);
    }
    if (r.kind != SitlFrameKind::duplicate) {
      write_row();
    }
    if (bridge.core().stopped() && !stop_reported) {
      stop_reported = true;
      std::fprintf(stderr, "sitl: physics stopped: %s (frozen until the autopilot restarts)\n",
                   bridge.core().message().c_str());
    }
    if (opt.realtime) {
      const double lag = target - bridge.core().t();
      max_lag = std::max(max_lag, lag);
      if (lag > 0.1 && seconds(now - last_lag_report) >= 5.0 && !opt.quiet) {
        std::fprintf(stderr, "sitl: warning: the physics is %.3f s behind the wall clock\n", lag);
        last_lag_report = now;
      }
    }
    if (opt.max_frames > 0 && bridge.counters().frames >= opt.max_frames) {
      end_message = fmt::format("{} frames", opt.max_frames);
      break;
    }
  }
  const SitlCounters& c = bridge.counters();
  const double wall = seconds(Clock::now() - wall0);
  const std::string summary =
      fmt::format("{} datagrams, {} frames, {} steps, {} lost, {} duplicated, {} restarts, {} malformed; t = {} s",
                  c.datagrams, c.frames, c.steps, c.lost, c.duplicates, c.restarts, c.malformed, bridge.core().t());
  if (writer) {
    writer->finish(end_reason, (end_message.empty() ? "" : end_message + ": ") + summary);
  }
  if (!opt.quiet) {
    std::fprintf(stderr, "sitl: %s: %s; %.3f s wall%s\n", end_message.c_str(), summary.c_str(), wall,
                 opt.realtime ? fmt::format(", largest lag {:.4f} s", max_lag).c_str() : "");
  }
  return 0;
}

}  // namespace

void register_sitl_command(CLI::App& app) {
  auto opt = std::make_shared<SitlOptions>();
  CLI::App* sub = app.add_subcommand(
      "sitl",
      "Serve ArduPilot's JSON SITL protocol (docs/sitl.md): listen on UDP for the autopilot's servo "
      "packets, fly the scenario's vehicle one frame per packet (lockstep, the default) or against the "
      "wall clock (--realtime), and answer each with the state as one JSON line. The scenario's sitl "
      "section maps the servo outputs to the commands. The log (-o) is uavdyn sim's CSV plus frame_count "
      "and pwm_1_us .. pwm_16_us (.. pwm_32_us when the map uses a channel above 16).");
  sub->add_option("scenario", opt->scenario, "scenario file (YAML) with a sitl section")
      ->required()
      ->check(input_file_check());
  sub->add_option("--port", opt->port, "UDP port to listen on (0: any free one, printed)")
      ->check(CLI::Range(0, 65535));
  sub->add_option("--bind", opt->bind, "IPv4 address to listen on (0.0.0.0: every interface)");
  auto* rt = sub->add_flag("--realtime", opt->realtime, "run the physics against the wall clock");
  auto* ls = sub->add_flag("--lockstep", opt->lockstep, "one physics frame per servo packet (the default)");
  rt->excludes(ls);
  sub->add_option("-o,--output", opt->output, "CSV log to write (default: output.file of the scenario; none)");
  sub->add_option("--max-frames", opt->max_frames, "end after this many frames (0: never)")
      ->check(CLI::Range(0L, 1000000000L));
  sub->add_option("--idle-exit", opt->idle_exit, "end after this many seconds without a packet (0: never)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_flag("-q,--quiet", opt->quiet, "print only the listening line, warnings and errors");
  set_action(sub, [opt] { return run_sitl(*opt); });
}

}  // namespace uavdyn::cli
