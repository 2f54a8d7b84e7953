#!/usr/bin/env python3
"""Eclipse Cyclone DDS peer for tests/dds_cyclone.rs: a real ROS 2 middleware talking to
`wheel-reconfig node` with ROS 2 topic and type naming (rt/<topic>, pkg::msg::dds_::Type_).

Usage: cyclone_peer.py MODE DOMAIN [NAMESPACE]; MODE is interop, latejoin, badinput or
latency. Progress goes to stderr; stdout carries `TERM` (the test then sends SIGTERM to the
node) and, last, one JSON line with what was received. Loopback only, no multicast.
"""
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field

os.environ["CYCLONEDDS_URI"] = (
    "<CycloneDDS><Domain id='any'><General><Interfaces><NetworkInterface name='lo'/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
    "<Peers><Peer address='127.0.0.1'/></Peers></Discovery></Domain></CycloneDDS>"
)

import cyclonedds.idl.annotations as annotate  # noqa: E402
from cyclonedds.core import InstanceState, Policy, Qos, ReadCondition, SampleState, ViewState, WaitSet  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import float32, float64, int32, sequence, uint8, uint32  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402


@dataclass
@annotate.final
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
@annotate.final
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
@annotate.final
class SoilParameters(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::SoilParameters_"):
    header: Header = field(default_factory=Header)
    n: float64 = 0.0
    kc: float64 = 0.0
    kphi: float64 = 0.0
    cohesion_pa: float64 = 0.0
    friction_angle_deg: float64 = 0.0
    shear_modulus_m: float64 = 0.0
    unit_weight_n_m3: float64 = 0.0


@dataclass
@annotate.final
class TerrainClass(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::TerrainClass_"):
    header: Header = field(default_factory=Header)
    soil: str = ""
    confidence: float32 = 0.0
    slope_deg: float64 = 0.0
    obstacle_height_m: float64 = 0.0
    has_soil_parameters: bool = False
    soil_parameters: SoilParameters = field(default_factory=SoilParameters)


@dataclass
@annotate.final
class WheelState(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::WheelState_"):
    header: Header = field(default_factory=Header)
    name: sequence[str] = field(default_factory=list)
    radius_m: sequence[float64] = field(default_factory=list)
    width_m: sequence[float64] = field(default_factory=list)
    angular_velocity_rad_s: sequence[float64] = field(default_factory=list)
    motor_current_a: sequence[float64] = field(default_factory=list)
    duty_cycle: sequence[float64] = field(default_factory=list)
    actuator_status: sequence[uint8] = field(default_factory=list)


@dataclass
@annotate.final
class WheelReconfig(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::WheelReconfig_"):
    header: Header = field(default_factory=Header)
    name: sequence[str] = field(default_factory=list)
    radius_m: sequence[float64] = field(default_factory=list)
    width_m: sequence[float64] = field(default_factory=list)
    source: uint8 = 0
    terrain_key: str = ""
    expected_slip: float64 = 0.0
    expected_power_w: float64 = 0.0
    expected_egp_pa: float64 = 0.0
    reason: str = ""


@dataclass
@annotate.final
class PwmSetpoint(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::PwmSetpoint_"):
    header: Header = field(default_factory=Header)
    name: sequence[str] = field(default_factory=list)
    duty_cycle: sequence[float64] = field(default_factory=list)


@dataclass
@annotate.final
class KeyValue(IdlStruct, typename="diagnostic_msgs::msg::dds_::KeyValue_"):
    key: str = ""
    value: str = ""


@dataclass
@annotate.final
class DiagnosticStatus(IdlStruct, typename="diagnostic_msgs::msg::dds_::DiagnosticStatus_"):
    level: uint8 = 0
    name: str = ""
    message: str = ""
    hardware_id: str = ""
    values: sequence[KeyValue] = field(default_factory=list)


@dataclass
@annotate.final
class DiagnosticArray(IdlStruct, typename="diagnostic_msgs::msg::dds_::DiagnosticArray_"):
    header: Header = field(default_factory=Header)
    status: sequence[DiagnosticStatus] = field(default_factory=list)


@dataclass
@annotate.final
class Log(IdlStruct, typename="rcl_interfaces::msg::dds_::Log_"):
    stamp: Time = field(default_factory=Time)
    level: uint8 = 0
    name: str = ""
    msg: str = ""
    file: str = ""
    function: str = ""
    line: uint32 = 0


@dataclass
@annotate.final
class Garbage(IdlStruct, typename="wheel_reconfig_msgs::msg::dds_::TerrainClass_"):
    """Same type name as TerrainClass, different layout: its bytes are malformed CDR."""
    junk: uint32 = 0xFFFFFFF0


WHEELS = ["front_left", "middle_left", "rear_left", "front_right", "middle_right", "rear_right"]
XCDR1 = Policy.DataRepresentation(use_cdrv0_representation=True)
RELIABLE = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.Volatile,
               Policy.History.KeepLast(10), XCDR1)
LATCHED = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.TransientLocal,
              Policy.History.KeepLast(1), XCDR1)


def log(*a):
    print(*a, file=sys.stderr, flush=True)


class Peer:
    def __init__(self, domain, ns, live_reader=True):
        self.ns = ns.rstrip("/")
        self.dp = DomainParticipant(domain)
        self.terrain_w = self.writer("terrain_class", TerrainClass)
        self.wheel_w = self.writer("wheel_state", WheelState)
        # Without a live wheel_reconfig reader, decisions are seen on /diagnostics only.
        self.reconfig_r = self.reader("wheel_reconfig", WheelReconfig, LATCHED) if live_reader else None
        self.pwm_r = self.reader("pwm_setpoint", PwmSetpoint, RELIABLE)
        self.diag_r = DataReader(self.dp, Topic(self.dp, "rt/diagnostics", DiagnosticArray), qos=RELIABLE)
        self.reconfigs = []
        self.pwm = []
        self.diags = []

    def name(self, topic):
        return f"rt{self.ns}/{topic}"

    def writer(self, topic, ty):
        return DataWriter(self.dp, Topic(self.dp, self.name(topic), ty), qos=RELIABLE)

    def reader(self, topic, ty, qos):
        return DataReader(self.dp, Topic(self.dp, self.name(topic), ty), qos=qos)

    def poll(self):
        for s in self.reconfig_r.take(N=100) if self.reconfig_r else []:
            if isinstance(s, WheelReconfig):
                self.reconfigs.append(reconfig_dict(s))
        for s in self.pwm_r.take(N=100):
            if isinstance(s, PwmSetpoint):
                self.pwm.append(list(s.duty_cycle))
        for s in self.diag_r.take(N=100):
            if isinstance(s, DiagnosticArray):
                self.diags.append({kv.key: kv.value for st in s.status for kv in st.values})

    def wheel_state(self, radius=0.13, omega=0.5, status=0, **override):
        msg = WheelState(name=list(WHEELS), radius_m=[radius] * 6, width_m=[0.35 - radius] * 6,
                         angular_velocity_rad_s=[omega] * 6, motor_current_a=[1.0] * 6,
                         duty_cycle=[10.0] * 6, actuator_status=[status] * 6)
        for k, v in override.items():
            setattr(msg, k, v)
        self.wheel_w.write(msg)

    def terrain(self, soil="dry_sand", slope=0.0, conf=0.9, obstacle=0.0, **override):
        msg = TerrainClass(soil=soil, confidence=conf, slope_deg=slope, obstacle_height_m=obstacle)
        for k, v in override.items():
            setattr(msg, k, v)
        self.terrain_w.write(msg)

    def drive_until(self, key, soil="dry_sand", slope=0.0, timeout=15.0, period=0.1):
        """Publishes terrain + wheel state at 1/period Hz until a reconfig with `key` arrives."""
        end = time.time() + timeout
        while time.time() < end:
            self.wheel_state()
            self.terrain(soil, slope)
            t0 = time.time()
            while time.time() - t0 < period:
                self.poll()
                if any(r["terrain_key"] == key for r in self.reconfigs):
                    return True
                if self.reconfig_r is None and self.diags and \
                        self.diags[-1].get("last_decision.terrain_key") == key:
                    return True
                time.sleep(0.005)
        log(f"timed out waiting for {key}; got {[r['terrain_key'] for r in self.reconfigs]}")
        return False


def reconfig_dict(s):
    return {"stamp": [s.header.stamp.sec, s.header.stamp.nanosec], "terrain_key": s.terrain_key, "source": int(s.source), "radius_m": list(s.radius_m),
            "width_m": list(s.width_m), "name": list(s.name), "expected_slip": s.expected_slip,
            "expected_power_w": s.expected_power_w, "expected_egp_pa": s.expected_egp_pa,
            "reason": s.reason}


def interop(p):
    ok_flat = p.drive_until("dry_sand/flat")
    ok_slope = p.drive_until("dry_sand/slope:20", slope=20.0)
    # PWM after the slope command (feed-forward; the test disables PI).
    end = time.time() + 1.0
    while time.time() < end:
        p.wheel_state(radius=0.17)
        p.terrain("dry_sand", 20.0)
        p.poll()
        time.sleep(0.05)
    pwm_after = p.pwm[-1] if p.pwm else []
    p.pwm.clear()
    print("TERM", flush=True)
    zero = False
    end = time.time() + 8.0
    while time.time() < end and not zero:
        p.poll()
        zero = any(d and all(x == 0.0 for x in d) for d in p.pwm)
        time.sleep(0.01)
    return {"ok_flat": ok_flat, "ok_slope": ok_slope, "reconfigs": p.reconfigs,
            "pwm_after": pwm_after, "zero_pwm_on_term": zero}


def latejoin(p, domain):
    """Three commands with or without a live reader, then a new participant's reader.

    The live reader must see the node's writer before any input (the writer exists from the
    node's start) and get each command once; the late reader, joining LATE_WAIT seconds
    after the last command, exactly the last one."""
    matched_first = None
    if p.reconfig_r is not None:
        end = time.time() + 20.0
        while time.time() < end and not p.reconfig_r.get_matched_publications():
            time.sleep(0.02)
        matched_first = len(p.reconfig_r.get_matched_publications())
    ok = [p.drive_until("dry_sand/flat"), p.drive_until("dry_sand/slope:10", slope=10.0),
          p.drive_until("dry_sand/slope:20", slope=20.0)]
    end = time.time() + float(os.environ.get("LATE_WAIT", "7.0"))
    while time.time() < end:
        p.poll()
        time.sleep(0.05)
    late_dp = DomainParticipant(domain)
    # Depth 10 on the reader, so that whatever the writer sends is seen (a depth-1 reader
    # would hide extra samples by keeping only the newest).
    deep = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.TransientLocal,
               Policy.History.KeepLast(10), XCDR1)
    r = DataReader(late_dp, Topic(late_dp, p.name("wheel_reconfig"), WheelReconfig), qos=deep)
    late = []
    end = time.time() + 4.0
    while time.time() < end:
        for s in r.take(N=100):
            if isinstance(s, WheelReconfig):
                late.append(s.terrain_key)
        p.poll()
        time.sleep(0.02)
    return {"ok": ok, "matched_before_first": matched_first, "live": p.reconfigs, "late": late}


def badinput(p, domain):
    ok_first = p.drive_until("dry_sand/flat")
    sp = SoilParameters(n=1.1, kc=1000.0, kphi=1e6, cohesion_pa=-5.0, friction_angle_deg=30.0,
                        shear_modulus_m=0.02, unit_weight_n_m3=15000.0)
    bad_terrain = [
        dict(slope=math.nan),
        dict(obstacle=-0.1),
        dict(soil="gravel"),
        dict(conf=1.5),
        dict(soil="", has_soil_parameters=True, soil_parameters=sp),
    ]
    for b in bad_terrain:
        p.terrain(**b)
    p.wheel_state(radius_m=[0.13] * 5)                      # mismatched length
    p.wheel_state(radius_m=[-0.13] * 6)                     # negative radius
    p.wheel_state(name=WHEELS[:5] + ["spare"])              # unknown wheel
    bad_dp = DomainParticipant(domain)
    gw = DataWriter(bad_dp, Topic(bad_dp, p.name("terrain_class"), Garbage), qos=RELIABLE)
    end = time.time() + 5.0
    while time.time() < end and not gw.get_matched_subscriptions():
        time.sleep(0.05)
    for _ in range(3):
        gw.write(Garbage())
    gw.wait_for_acks(duration(seconds=2))
    p.terrain_w.wait_for_acks(duration(seconds=2))
    p.wheel_w.wait_for_acks(duration(seconds=2))
    ok_after = p.drive_until("dry_sand/slope:10", slope=10.0)
    # Wait for a /diagnostics report made after the last decision.
    p.poll()
    p.diags.clear()
    end = time.time() + 6.0
    while time.time() < end:
        p.wheel_state()
        p.poll()
        if p.diags and p.diags[-1].get("last_decision.terrain_key") == "dry_sand/slope:10":
            break
        time.sleep(0.1)
    counted = p.diags[-1] if p.diags else {}
    # Flood: 2000 invalid messages as fast as possible, then good input must still work.
    for _ in range(2000):
        p.terrain(slope=math.nan)
    ok_flood = p.drive_until("dry_sand/slope:20", slope=20.0)
    p.diags.clear()
    end = time.time() + 6.0
    while time.time() < end:
        p.poll()
        if p.diags and p.diags[-1].get("last_decision.terrain_key") == "dry_sand/slope:20":
            break
        time.sleep(0.1)
    return {"ok_first": ok_first, "ok_after": ok_after, "diagnostics": counted,
            "ok_flood": ok_flood, "after_flood": p.diags[-1] if p.diags else {},
            "reconfigs": [r["terrain_key"] for r in p.reconfigs]}


def latency(p, n):
    """Round trips terrain_class -> wheel_reconfig; alternates slopes so each message decides."""
    p.drive_until("dry_sand/flat")
    waitset = WaitSet(p.dp)
    waitset.attach(ReadCondition(p.reconfig_r, ViewState.Any | InstanceState.Any | SampleState.NotRead))
    samples = []
    keys = [("dry_sand/slope:20", 20.0), ("dry_sand/flat", 0.0)]
    for i in range(n):
        key, slope = keys[i % 2]
        p.reconfigs.clear()
        t0 = time.perf_counter()
        p.terrain("dry_sand", slope)
        got = False
        # Block on a wait set rather than spin: a spinning peer takes a whole core from the
        # node on this 2-core machine and the measurement becomes one of the scheduler.
        while not got and time.perf_counter() - t0 < 1.0:
            waitset.wait(duration(milliseconds=50))
            for s in p.reconfig_r.take(N=10):
                if isinstance(s, WheelReconfig) and s.terrain_key == key:
                    got = True
        if got:
            samples.append((time.perf_counter() - t0) * 1e3)
        p.wheel_state()
        time.sleep(0.02)
    samples.sort()
    pick = lambda q: samples[min(len(samples) - 1, int(q * len(samples)))] if samples else None  # noqa: E731
    return {"n": n, "received": len(samples), "p50_ms": pick(0.5), "p99_ms": pick(0.99),
            "max_ms": samples[-1] if samples else None}


def load(p, seconds, rate):
    """Publishes terrain_class and wheel_state at `rate` Hz for `seconds` (memory under load)."""
    p.drive_until("dry_sand/flat")
    print("LOADING", flush=True)
    n = 0
    t0 = time.time()
    while time.time() - t0 < seconds:
        slope = [0.0, 10.0, 20.0, 5.0][(n // 50) % 4]
        p.terrain("dry_sand", slope)
        p.wheel_state()
        p.poll()
        p.reconfigs = p.reconfigs[-10:]
        p.pwm = p.pwm[-10:]
        p.diags = p.diags[-2:]
        n += 1
        time.sleep(max(0.0, t0 + n / rate - time.time()))
    return {"sent": n, "seconds": seconds, "diagnostics": p.diags[-1] if p.diags else {}}


def ondemand(p):
    """An unknown soil (estimated parameters far from every table soil) on a 7 degree slope,
    until a SIMULATED (1) or FALLBACK (2) command arrives."""
    sp = SoilParameters(n=0.9, kc=5000.0, kphi=3.0e6, cohesion_pa=2500.0, friction_angle_deg=35.0,
                        shear_modulus_m=0.015, unit_weight_n_m3=15000.0)
    p.drive_until("dry_sand/flat", timeout=20.0)
    end = time.time() + 30.0
    while time.time() < end:
        p.wheel_state()
        p.terrain("", 7.0, has_soil_parameters=True, soil_parameters=sp)
        p.poll()
        if any(r["source"] in (1, 2) for r in p.reconfigs) or \
                (p.diags and p.diags[-1].get("last_decision.source") in ("SIMULATED", "FALLBACK")):
            break
        time.sleep(0.1)
    return {"reconfigs": p.reconfigs, "diagnostics": p.diags[-1] if p.diags else {}}


def rosout(p):
    """Reads /rosout as rcl's subscribers do (reliable, transient-local, depth 1000) while
    driving one decision; reports the lines and how many /rosout writers matched."""
    qos = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.TransientLocal,
              Policy.History.KeepLast(1000), XCDR1)
    r = DataReader(p.dp, Topic(p.dp, "rt/rosout", Log), qos=qos)
    logs = []

    def take():
        for s in r.take(N=100):
            if isinstance(s, Log):
                logs.append({"level": int(s.level), "name": s.name, "msg": s.msg,
                             "function": s.function})
    ok = p.drive_until("dry_sand/flat")
    end = time.time() + 3.0
    while time.time() < end and not any("wheel_reconfig r = " in x["msg"] for x in logs):
        take()
        time.sleep(0.05)
    take()
    return {"ok": ok, "logs": logs, "writers": len(r.get_matched_publications())}


def main():
    mode, domain = sys.argv[1], int(sys.argv[2])
    ns = sys.argv[3] if len(sys.argv) > 3 else ""
    p = Peer(domain, ns, live_reader=os.environ.get("LIVE_READER", "1") == "1")
    if mode == "interop":
        out = interop(p)
    elif mode == "latejoin":
        out = latejoin(p, domain)
    elif mode == "badinput":
        out = badinput(p, domain)
    elif mode == "latency":
        out = latency(p, int(os.environ.get("LATENCY_SAMPLES", "200")))
    elif mode == "rosout":
        out = rosout(p)
    elif mode == "ondemand":
        out = ondemand(p)
    elif mode == "load":
        out = load(p, float(os.environ.get("LOAD_SECONDS", "180")), 100.0)
    else:
        raise SystemExit(f"unknown mode {mode}")
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
