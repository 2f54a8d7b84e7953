#!/usr/bin/env python3
"""Cyclone DDS publishers for tests/record_dds.rs: three topics with different offered QoS,
one of a type only a --msg-dir defines. Each writer waits until the recorder's reader has
matched it, then publishes; the last stdout line is JSON with the exact bytes written
(encapsulation header included) per topic.

Usage: record_peer.py DOMAIN
"""
import json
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
from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import array, float32, float64, int32, sequence, uint8, uint32  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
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
class Inner(IdlStruct, typename="probe_msgs::msg::dds_::Inner_"):
    a: int32 = 0
    b: array[float32, 3] = field(default_factory=lambda: [0.0, 0.0, 0.0])


@dataclass
@annotate.final
class Probe(IdlStruct, typename="probe_msgs::msg::dds_::Probe_"):
    header: Header = field(default_factory=Header)
    inner: Inner = field(default_factory=Inner)
    more: sequence[Inner] = field(default_factory=list)
    value: float64 = 0.0
    label: str = ""


XCDR1 = Policy.DataRepresentation(use_cdrv0_representation=True)
LATCHED = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.TransientLocal,
              Policy.History.KeepLast(1), Policy.Deadline(duration(seconds=2.5)),
              Policy.Lifespan(duration(seconds=7)),
              Policy.Liveliness.Automatic(duration(seconds=4)), XCDR1)
BEST_EFFORT = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile,
                  Policy.History.KeepLast(5), XCDR1)
RELIABLE = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.Volatile,
               Policy.History.KeepLast(10), XCDR1)


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def main():
    dp = DomainParticipant(int(sys.argv[1]))
    specs = [
        ("/rec/latched", WheelState, LATCHED),
        ("/rec/best_effort", WheelState, BEST_EFFORT),
        ("/rec/probe", Probe, RELIABLE),
    ]
    writers = [(name, DataWriter(dp, Topic(dp, "rt" + name, ty), qos=q), q) for name, ty, q in specs]
    end = time.time() + 20.0
    while time.time() < end and not all(w.get_matched_subscriptions() for _, w, _ in writers):
        time.sleep(0.02)
    matched = {name: len(w.get_matched_subscriptions()) for name, w, _ in writers}
    log("matched", matched)
    sent = {}
    ws = WheelState(header=Header(stamp=Time(12, 345), frame_id="base"), name=["a", "bc", "def"],
                    radius_m=[0.1, 0.2, 0.3], width_m=[0.2, 0.15, 0.1], angular_velocity_rad_s=[1, 2, 3],
                    motor_current_a=[0.5, 0.5, 0.5], duty_cycle=[10, -20, 30], actuator_status=[0, 1, 2])
    msgs = {
        "/rec/latched": [ws],
        # 6 statuses: a body length that is not a multiple of 4.
        "/rec/best_effort": [WheelState(name=["x"], radius_m=[0.13 + 0.01 * i], actuator_status=[1] * (i + 1))
                             for i in range(5)],
        "/rec/probe": [Probe(header=Header(stamp=Time(1, 2), frame_id="probe"),
                             inner=Inner(a=-7, b=[1.5, 2.5, 3.5]),
                             more=[Inner(a=1, b=[0.0, 1.0, 2.0]), Inner(a=2, b=[3.0, 4.0, 5.0])],
                             value=6.25, label="hello")],
    }
    for name, w, q in writers:
        sent[name] = []
        for m in msgs[name]:
            w.write(m)
            sent[name].append(m.serialize().hex())
            if q is BEST_EFFORT:
                time.sleep(0.05)
    for name, w, q in writers:
        if q is not BEST_EFFORT:
            w.wait_for_acks(duration(seconds=3))
    print(json.dumps({"matched": matched, "sent": sent}), flush=True)
    # Stay until killed, so the recorder still sees the writers when it finishes.
    time.sleep(30)


if __name__ == "__main__":
    main()
