// Throughput of `uavdyn sitl --lockstep` (issue #19, "in lockstep the bridge must not be the
// bottleneck"): this program is the autopilot's side of ArduPilot's JSON SITL protocol
// (libraries/SITL/examples/JSON/readme.md) against a real bridge process on 127.0.0.1. Each
// iteration is one lockstep frame: one binary servo packet out (uavdyn/sitl/servo_packet.hpp), then
// wait for the JSON line back; one packet in flight at a time, as ArduPilot does in lockstep.
//   BM_SitlLockstep/log:L/channels:C   L = 0 without a log, 1 with the CSV log (-o, to a file in a
//                                      temporary folder); C = 16 or 32 (the packet's channel count)
// Items are frames (items_per_second = frames/s of the round trip, client and scheduling
// included); bridge_cpu_us is the bridge process's CPU time per frame (/proc/PID/schedstat) and
// bridge_fps_1core = 1 / that: the frames per second the bridge sustains on one core of its own. The vehicle is the Aerosonde
// of tests/cli/sitl_client.py (RK4, no sensors) at 400 Hz (ArduPlane's SIM_RATE_HZ); the client
// restarts it every 4000 frames (10 s of flight, the frame count back to 0) so that it never
// reaches the ground, and checks that each reply is a JSON line with the expected timestamp.
// The bridge binary: $UAVDYN_CLI, else the CLI of this build tree (UAVDYN_CLI_PATH).
// To pin both ends to one core: taskset -c 0 bench_sitl.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "uavdyn/sitl/servo_packet.hpp"

extern char** environ;

namespace {

constexpr int kRate = 400;                 // Hz
constexpr std::uint32_t kRestartEvery = 4000;  // frames (10 s at 400 Hz)

constexpr const char* kScenario = R"(vehicle: aerosonde
earth: {model: flat, origin: {lat_deg: 36.6, lon_deg: -121.9, h_m: 0}}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
initial:
  position: {north_m: 0, east_m: 0, down_m: -300}
  velocity: {body_mps: [25, 0, 0]}
  euler_deg: {roll: 0, pitch: 0, yaw: 0}
controls:
  throttle: 0.5
simulation: {duration_s: 3600, integrator: rk4, step_s: 0.0025}
sitl:
  pause_after_s: 5
  channels:
    - {channel: 1, control: aileron, max_deg: 20}
    - {channel: 2, control: elevator, max_deg: 20}
    - {channel: 3, control: throttle}
    - {channel: 4, control: rudder, max_deg: 20}
)";

std::string cli_path() {
  if (const char* e = std::getenv("UAVDYN_CLI")) {
    return e;
  }
#ifdef UAVDYN_CLI_PATH
  return UAVDYN_CLI_PATH;
#else
  return "uavdyn";
#endif
}

/// A `uavdyn sitl` process listening on a free port of 127.0.0.1, stopped (SIGTERM) at the end.
class BridgeProcess {
 public:
  BridgeProcess(bool log, std::string& error) {
    char tmpl[] = "/tmp/bench_sitl.XXXXXX";
    if (::mkdtemp(tmpl) == nullptr) {
      error = "mkdtemp failed";
      return;
    }
    dir_ = tmpl;
    const std::string scenario = dir_ + "/sitl.yaml";
    std::ofstream(scenario) << kScenario;
    int err_pipe[2];
    if (::pipe(err_pipe) != 0) {
      error = "pipe failed";
      return;
    }
    std::vector<std::string> args{cli_path(), "sitl", scenario, "--lockstep", "--port", "0", "-q"};
    if (log) {
      args.insert(args.end(), {"-o", dir_ + "/sitl.csv"});
    }
    std::vector<char*> argv;
    for (std::string& a : args) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, err_pipe[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&fa, err_pipe[0]);
    const int rc = ::posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(err_pipe[1]);
    if (rc != 0) {
      ::close(err_pipe[0]);
      pid_ = -1;
      error = "cannot start " + args[0] + ": " + std::strerror(rc);
      return;
    }
    // "sitl: listening on UDP 127.0.0.1:PORT (lockstep)"
    std::string line;
    char c = 0;
    while (::read(err_pipe[0], &c, 1) == 1 && c != '\n') {
      line += c;
    }
    err_fd_ = err_pipe[0];
    const std::size_t colon = line.find("127.0.0.1:");
    if (colon == std::string::npos) {
      error = "no listening line from the bridge: " + line;
      return;
    }
    port_ = std::atoi(line.c_str() + colon + 10);
  }
  ~BridgeProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (err_fd_ >= 0) {
      ::close(err_fd_);
    }
    if (!dir_.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(dir_, ec);
    }
  }
  BridgeProcess(const BridgeProcess&) = delete;
  BridgeProcess& operator=(const BridgeProcess&) = delete;

  int port() const { return port_; }
  /// The bridge's CPU time so far (ns, user and system: /proc/PID/schedstat's first field), or -1.
  double cpu_ns() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/schedstat");
    double ns = -1.0;
    in >> ns;
    return in ? ns : -1.0;
  }

 private:
  std::string dir_;
  pid_t pid_ = -1;
  int err_fd_ = -1;
  int port_ = 0;
};

/// A connected UDP socket to the bridge with a 5 s receive timeout.
struct ClientSocket {
  explicit ClientSocket(int port) {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
    timeval tv{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    ok = fd >= 0 && ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) == 0;
  }
  ~ClientSocket() {
    if (fd >= 0) {
      ::close(fd);
    }
  }
  ClientSocket(const ClientSocket&) = delete;
  ClientSocket& operator=(const ClientSocket&) = delete;
  int fd = -1;
  bool ok = false;
};

/// The timestamp of a reply "\n{\"timestamp\":T,...", or -1 when it is not one.
double reply_timestamp(const char* data, std::size_t n) {
  static constexpr char kHead[] = "\n{\"timestamp\":";
  if (n < sizeof(kHead) || std::memcmp(data, kHead, sizeof(kHead) - 1) != 0 || data[n - 1] != '\n') {
    return -1.0;
  }
  return std::strtod(data + sizeof(kHead) - 1, nullptr);
}

void BM_SitlLockstep(benchmark::State& state) {
  const bool log = state.range(0) != 0;
  const int channels = static_cast<int>(state.range(1));
  std::string error;
  BridgeProcess bridge(log, error);
  if (!error.empty()) {
    state.SkipWithError(error.c_str());
    return;
  }
  ClientSocket sock(bridge.port());
  if (!sock.ok) {
    state.SkipWithError("cannot open the client socket");
    return;
  }
  uavdyn::ServoPacket p;
  p.frame_rate = kRate;
  p.channel_count = channels;
  for (int i = 0; i < channels; ++i) {
    p.pwm[static_cast<std::size_t>(i)] = 1500;
  }
  std::array<std::uint8_t, uavdyn::ServoPacket::kSize32> out{};
  std::array<char, 2048> in{};
  std::uint32_t k = 0;
  const double cpu0 = bridge.cpu_ns();
  for (auto _ : state) {
    p.frame_count = k;
    p.pwm[1] = static_cast<std::uint16_t>(1500 + (k % 400 < 200 ? 50 : -50));  // an elevator square wave, 1 Hz
    const std::size_t size = uavdyn::write_servo_packet(p, out.data());
    if (::send(sock.fd, out.data(), size, 0) != static_cast<ssize_t>(size)) {
      state.SkipWithError("send failed");
      break;
    }
    const ssize_t n = ::recv(sock.fd, in.data(), in.size(), 0);
    if (n <= 0) {
      state.SkipWithError("no reply within 5 s");
      break;
    }
    // Frame k (k-th since the restart, 0-based) ends at (k + 1) / rate.
    const double t = reply_timestamp(in.data(), static_cast<std::size_t>(n));
    if (!(std::abs(t - (k + 1) / static_cast<double>(kRate)) < 1e-9)) {
      state.SkipWithError(("unexpected reply: " + std::string(in.data(), static_cast<std::size_t>(n))).c_str());
      break;
    }
    k = k + 1 == kRestartEvery ? 0 : k + 1;
  }
  const double cpu = bridge.cpu_ns() - cpu0;
  state.SetItemsProcessed(state.iterations());
  if (cpu0 >= 0.0 && cpu > 0.0) {
    // The bridge's own cost: its CPU time per frame (receive, physics, reply, log), and the frames
    // per second it would sustain on one core of its own if it never waited for the client.
    state.counters["bridge_cpu_us"] = cpu / 1e3 / static_cast<double>(state.iterations());
    state.counters["bridge_fps_1core"] = static_cast<double>(state.iterations()) / (cpu / 1e9);
  }
}
BENCHMARK(BM_SitlLockstep)
    ->ArgsProduct({{0, 1}, {16, 32}})
    ->ArgNames({"log", "channels"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
