#!/usr/bin/python3
"""The autopilot's side of ArduPilot's JSON SITL protocol (ArduPilot,
libraries/SITL/examples/JSON/readme.md), written from the documentation with the standard
library only: binary servo packets out (little-endian uint16 magic 18458, uint16 frame_rate,
uint32 frame_count, uint16 pwm[16]), JSON lines in.

    sitl_client.py UAVDYN WORKDIR          the checks of tests/cli/sitl.sh
    sitl_client.py UAVDYN WORKDIR --bench N [--no-log]  N lockstep frames as fast as the bridge
                                           answers (the profile of docs/sitl.md, "Throughput")
"""
import csv
import json
import os
import re
import socket
import struct
import subprocess
import sys
import time

UAVDYN, WORK = sys.argv[1], sys.argv[2]
RATE = 64  # Hz: the step 1/64 s is exact in binary, as the scenario's step_s

SCENARIO = """vehicle: aerosonde
earth: {model: flat, origin: {lat_deg: 36.6, lon_deg: -121.9, h_m: 0}}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
initial:
  position: {north_m: 0, east_m: 0, down_m: -300}
  velocity: {body_mps: [25, 0, 0]}
  euler_deg: {roll: 0, pitch: 0, yaw: 0}
controls:
  throttle: 0.5
  events:
    - {type: step, channel: elevator, start_s: 1.0, amplitude_deg: 10}
simulation: {duration_s: 2, integrator: rk4, step_s: 0.015625}
output: {rate_hz: 64}
sitl:
  pause_after_s: 0.3
  channels:
    - {channel: 1, control: aileron, max_deg: 20}
    - {channel: 2, control: elevator, max_deg: 20}
    - {channel: 3, control: throttle}
    - {channel: 4, control: rudder, max_deg: 20}
"""


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def packet(count, elevator=1500, throttle=1500, rate=RATE):
    pwm = [1500] * 16
    pwm[1], pwm[2] = elevator, throttle
    return struct.pack("<HHI16H", 18458, rate, count, *pwm)


class Bridge:
    def __init__(self, scenario, log, *extra):
        self.proc = subprocess.Popen([UAVDYN, "sitl", scenario, "--port", "0", *(["-o", log] if log else []), *extra],
                                     stderr=subprocess.PIPE, text=True)
        first = self.proc.stderr.readline()
        m = re.search(r"listening on UDP [0-9.]+:(\d+)", first)
        if not m:
            fail("no listening line: " + first)
        self.addr = ("127.0.0.1", int(m.group(1)))
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(5.0)

    def send(self, data):
        self.sock.sendto(data, self.addr)

    def frame(self, data):
        self.send(data)
        line, _ = self.sock.recvfrom(4096)
        return json.loads(line.decode())

    def no_reply(self, data):
        self.send(data)
        self.sock.settimeout(0.2)
        try:
            self.sock.recvfrom(4096)
            fail("a reply to a malformed datagram")
        except socket.timeout:
            pass
        self.sock.settimeout(5.0)

    def finish(self):
        err = self.proc.stderr.read()
        if self.proc.wait(timeout=30) != 0:
            fail("bridge exit status %d: %s" % (self.proc.returncode, err))
        return err


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return rows[0], rows[1:]


def schedule(k):
    return 1750 if k >= RATE else 1500  # +0.5 of 20 deg = the sim's 10 deg step at 1 s


def same_trajectory():
    scen = os.path.join(WORK, "sitl.yaml")
    subprocess.run([UAVDYN, "sim", scen, "-o", os.path.join(WORK, "sim.csv"), "-q"], check=True)
    b = Bridge(scen, os.path.join(WORK, "sitl.csv"), "--max-frames", str(2 * RATE), "-q")
    for k in range(2 * RATE):
        reply = b.frame(packet(k, elevator=schedule(k)))
        if reply["timestamp"] != (k + 1) / RATE:
            fail("frame %d: timestamp %r" % (k, reply["timestamp"]))
        for key in ("imu", "position", "velocity", "quaternion", "airspeed"):
            if key not in reply:
                fail("reply lacks " + key)
    b.finish()
    h_sim, sim = read_csv(os.path.join(WORK, "sim.csv"))
    h_sitl, sitl = read_csv(os.path.join(WORK, "sitl.csv"))
    if len(sim) != len(sitl) or len(sim) != 2 * RATE + 1:
        fail("rows: sim %d, sitl %d" % (len(sim), len(sitl)))
    common = [c for c in h_sim if c in h_sitl]
    if len(common) < 40 or "pwm_2_us" not in h_sitl or "frame_count" not in h_sitl:
        fail("columns: %s" % h_sitl)
    for r_sim, r_sitl in zip(sim, sitl):
        for c in common:
            a, b_ = r_sim[h_sim.index(c)], r_sitl[h_sitl.index(c)]
            if a != b_:  # the shortest round-trip text of the same double: bit for bit
                fail("t = %s: %s differs: sim %s, sitl %s" % (r_sim[0], c, a, b_))
    print("same trajectory: %d rows x %d columns bit for bit" % (len(sim), len(common)))


def faults():
    scen = os.path.join(WORK, "sitl.yaml")
    b = Bridge(scen, os.path.join(WORK, "faults.csv"), "--idle-exit", "1.0")
    for k in range(10):
        last = b.frame(packet(k))
    for _ in range(5):  # a burst of duplicates: the same state again, no physics
        if b.frame(packet(9)) != last:
            fail("a duplicate frame changed the state")
    b.no_reply(struct.pack("<HHI16H", 12345, RATE, 10, *([1500] * 16)))  # wrong magic
    b.no_reply(packet(10)[:-2])                                          # wrong size
    b.no_reply(bytes(range(40)))                                         # garbage
    time.sleep(0.6)  # past pause_after_s = 0.3: the bridge pauses
    if b.frame(packet(12))["timestamp"] != 11 / RATE:  # frames 10 (sent only malformed) and 11 lost: counted, one step
        fail("after the pause")
    if b.frame(packet(0))["timestamp"] != 1 / RATE:  # restart: back to the start, one frame
        fail("after the restart")
    err = b.finish()
    for want in ("ignored 1 malformed", "paused", "resumed", "restarted", "3 malformed", "5 duplicated",
                 "1 restarts", "2 lost"):
        if want not in err:
            fail("stderr lacks '%s':\n%s" % (want, err))
    print("faults: duplicates, malformed, pause, loss and restart handled")


def packet32(count, pwm, rate=RATE):
    return struct.pack("<HHI32H", 29569, rate, count, *pwm)


def pwm_columns(header):
    return [c for c in header if c.startswith("pwm_")]


def channels32():
    """The log's PWM columns: 16 for a map within outputs 1..16 (whatever the packets carry), 32
    when the map uses an output above 16; a 16-channel packet then logs 0 above 16 and leaves the
    unmapped throttle at the scenario's base."""
    want32 = ["pwm_%d_us" % i for i in range(1, 33)]
    # The default map (outputs 1..4), 32-channel packets: pwm_1 .. pwm_16 only.
    scen = os.path.join(WORK, "sitl.yaml")
    log = os.path.join(WORK, "ch16.csv")
    b = Bridge(scen, log, "--max-frames", "2", "-q")
    for k in range(2):
        b.frame(packet32(k, [1000 + 10 * i + k for i in range(32)]))
    b.finish()
    header, _ = read_csv(log)
    if pwm_columns(header) != want32[:16]:
        fail("16-channel map: PWM columns %s" % pwm_columns(header))
    # The throttle on output 20.
    scen20 = os.path.join(WORK, "sitl20.yaml")
    with open(scen20, "w") as f:
        f.write(SCENARIO.replace("{channel: 3, control: throttle}", "{channel: 20, control: throttle}"))
    log = os.path.join(WORK, "ch32.csv")
    b = Bridge(scen20, log, "--max-frames", "3", "-q")
    sent = []
    for k in range(2):
        pwm = [1100 + 10 * i + k for i in range(32)]
        sent.append(pwm)
        b.frame(packet32(k, pwm))
    b.frame(packet(2))  # a 16-channel packet: outputs 17..32 absent
    sent.append([1500] * 16 + [0] * 16)
    b.finish()
    header, rows = read_csv(log)
    if pwm_columns(header) != want32 or header.index("pwm_1_us") != header.index("frame_count") + 1:
        fail("32-channel map: PWM columns %s" % pwm_columns(header))
    if len(rows) != 4:
        fail("32-channel map: %d rows" % len(rows))
    first = header.index("pwm_1_us")
    for k in range(3):
        logged = [float(v) for v in rows[k + 1][first:first + 32]]
        if logged != [float(v) for v in sent[k]]:
            fail("frame %d: logged PWM %s, sent %s" % (k, logged, sent[k]))
    thr = [float(r[header.index("throttle")]) for r in rows[1:]]
    # The map's law on output 20 (pwm_min 1000, pwm_max 2000), the same double operations; the
    # 16-channel packet leaves the base 0.5.
    want = [(sent[0][19] - 1000) / 1000, (sent[1][19] - 1000) / 1000, 0.5]
    if thr != want:
        fail("throttle from output 20: %s, want %s" % (thr, want))
    print("32 channels: 16 PWM columns for a map within 1..16, 32 for output 20, values as sent")


def bench(n, log=True):
    """n lockstep frames; the frame count restarts every 256 frames (4 s of flight) so that the
    vehicle never reaches the ground and every frame takes a physics step."""
    scen = os.path.join(WORK, "sitl.yaml")
    b = Bridge(scen, os.path.join(WORK, "bench.csv") if log else "", "--max-frames", str(n), "-q")
    t0 = time.perf_counter()
    for k in range(n):
        b.send(packet(k % 256, elevator=schedule(k % 256)))
        b.sock.recvfrom(4096)
    dt = time.perf_counter() - t0
    b.finish()
    print("%d lockstep frames in %.3f s: %.0f frames/s (client and bridge on this machine)" % (n, dt, n / dt))


with open(os.path.join(WORK, "sitl.yaml"), "w") as f:
    f.write(SCENARIO)
if len(sys.argv) > 4 and sys.argv[3] == "--bench":
    bench(int(sys.argv[4]), log="--no-log" not in sys.argv[5:])
else:
    same_trajectory()
    faults()
    channels32()
