#!/usr/bin/env python3
"""ROS 2 parameter client over Eclipse Cyclone DDS, as rmw_cyclonedds_cpp puts services on
DDS (what `ros2 param` does on that middleware), for tests/param_services.rs.

Requests go on rq/<node>/<srv>Request, replies come on rr/<node>/<srv>Reply, types
rcl_interfaces::srv::dds_::<Srv>_Request_/_Response_, each sample starting with the header
{uint64 client id; int64 sequence number} that the reply must repeat.

Usage: param_peer.py MODE DOMAIN NODE_FQN [NAMESPACE]; MODE is `params` or `latency`.
Prints one JSON line with what it saw. Loopback only.
"""
import json
import os
import random
import sys
import time
import types
from dataclasses import dataclass, field

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cyclone_peer  # noqa: E402  (sets CYCLONEDDS_URI: loopback, no multicast)

import cyclonedds.idl.annotations as annotate  # noqa: E402
from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import float64, int32, int64, sequence, uint8, uint32, uint64  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402

BOOL, INTEGER, DOUBLE, STRING, STRING_ARRAY = 1, 2, 3, 4, 9


@dataclass
@annotate.final
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
@annotate.final
class ParameterValue(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterValue_"):
    type: uint8 = 0
    bool_value: bool = False
    integer_value: int64 = 0
    double_value: float64 = 0.0
    string_value: str = ""
    byte_array_value: sequence[uint8] = field(default_factory=list)
    bool_array_value: sequence[bool] = field(default_factory=list)
    integer_array_value: sequence[int64] = field(default_factory=list)
    double_array_value: sequence[float64] = field(default_factory=list)
    string_array_value: sequence[str] = field(default_factory=list)


@dataclass
@annotate.final
class Parameter(IdlStruct, typename="rcl_interfaces::msg::dds_::Parameter_"):
    name: str = ""
    value: ParameterValue = field(default_factory=ParameterValue)


@dataclass
@annotate.final
class ParameterEvent(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterEvent_"):
    stamp: Time = field(default_factory=Time)
    node: str = ""
    new_parameters: sequence[Parameter] = field(default_factory=list)
    changed_parameters: sequence[Parameter] = field(default_factory=list)
    deleted_parameters: sequence[Parameter] = field(default_factory=list)


@dataclass
@annotate.final
class FloatingPointRange(IdlStruct, typename="rcl_interfaces::msg::dds_::FloatingPointRange_"):
    from_value: float64 = 0.0
    to_value: float64 = 0.0
    step: float64 = 0.0


@dataclass
@annotate.final
class IntegerRange(IdlStruct, typename="rcl_interfaces::msg::dds_::IntegerRange_"):
    from_value: int64 = 0
    to_value: int64 = 0
    step: uint64 = 0


@dataclass
@annotate.final
class ParameterDescriptor(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterDescriptor_"):
    name: str = ""
    type: uint8 = 0
    description: str = ""
    additional_constraints: str = ""
    read_only: bool = False
    dynamic_typing: bool = False
    floating_point_range: sequence[FloatingPointRange, 1] = field(default_factory=list)
    integer_range: sequence[IntegerRange, 1] = field(default_factory=list)


@dataclass
@annotate.final
class SetParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::SetParametersResult_"):
    successful: bool = False
    reason: str = ""


@dataclass
@annotate.final
class ListParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::ListParametersResult_"):
    names: sequence[str] = field(default_factory=list)
    prefixes: sequence[str] = field(default_factory=list)


def srv(name, req_fields, rep_fields):
    """Request and reply classes with rmw_cyclonedds_cpp's header in front."""
    def make(suffix, fields):
        ns = {"__annotations__": {"client_id": uint64, "sequence": int64}, "client_id": 0, "sequence": 0}
        for fname, (ftype, default) in fields.items():
            ns["__annotations__"][fname] = ftype
            ns[fname] = field(default_factory=default) if callable(default) else default
        cls = types.new_class(f"{name}{suffix}", (IdlStruct,),
                              {"typename": f"rcl_interfaces::srv::dds_::{name}_{suffix}_"},
                              lambda body: body.update(ns))
        return dataclass(annotate.final(cls))
    return make("Request", req_fields), make("Response", rep_fields)


SERVICES = {
    "list_parameters": srv("ListParameters",
                           {"prefixes": (sequence[str], list), "depth": (uint64, 0)},
                           {"result": (ListParametersResult, ListParametersResult)}),
    "get_parameters": srv("GetParameters", {"names": (sequence[str], list)},
                          {"values": (sequence[ParameterValue], list)}),
    "get_parameter_types": srv("GetParameterTypes", {"names": (sequence[str], list)},
                               {"types": (sequence[uint8], list)}),
    "set_parameters": srv("SetParameters", {"parameters": (sequence[Parameter], list)},
                          {"results": (sequence[SetParametersResult], list)}),
    "set_parameters_atomically": srv("SetParametersAtomically",
                                     {"parameters": (sequence[Parameter], list)},
                                     {"result": (SetParametersResult, SetParametersResult)}),
    "describe_parameters": srv("DescribeParameters", {"names": (sequence[str], list)},
                               {"descriptors": (sequence[ParameterDescriptor], list)}),
}

XCDR1 = Policy.DataRepresentation(use_cdrv0_representation=True)
SERVICE_QOS = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.Volatile,
                  Policy.History.KeepLast(10), XCDR1)
EVENTS_QOS = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.Durability.Volatile,
                 Policy.History.KeepLast(1000), XCDR1)


class ParamClient:
    def __init__(self, dp, fqn):
        self.client_id = random.getrandbits(63)
        self.seq = 0
        self.ends = {}
        base = fqn.strip("/")
        for name, (req, rep) in SERVICES.items():
            w = DataWriter(dp, Topic(dp, f"rq/{base}/{name}Request", req), qos=SERVICE_QOS)
            r = DataReader(dp, Topic(dp, f"rr/{base}/{name}Reply", rep), qos=SERVICE_QOS)
            self.ends[name] = (req, w, r)

    def wait_for_services(self, timeout=20.0):
        """As rmw_cyclonedds_cpp's service_server_is_available: both ends matched."""
        end = time.time() + timeout
        while time.time() < end:
            if all(w.get_matched_subscriptions() and r.get_matched_publications()
                   for _, w, r in self.ends.values()):
                return True
            time.sleep(0.02)
        return False

    def call(self, name, timeout=5.0, **fields):
        req, w, r = self.ends[name]
        self.seq += 1
        w.write(req(client_id=self.client_id, sequence=self.seq, **fields))
        end = time.time() + timeout
        while time.time() < end:
            for s in r.take(N=10):
                if getattr(s, "client_id", None) == self.client_id and s.sequence == self.seq:
                    return s
            time.sleep(0.0005)
        raise TimeoutError(f"{name}: no reply")


def value(v):
    return {BOOL: v.bool_value, INTEGER: v.integer_value, DOUBLE: v.double_value,
            STRING: v.string_value, STRING_ARRAY: list(v.string_array_value)}.get(v.type)


def param(name, v):
    if isinstance(v, bool):
        return Parameter(name, ParameterValue(type=BOOL, bool_value=v))
    if isinstance(v, int):
        return Parameter(name, ParameterValue(type=INTEGER, integer_value=v))
    if isinstance(v, float):
        return Parameter(name, ParameterValue(type=DOUBLE, double_value=v))
    if isinstance(v, list):
        return Parameter(name, ParameterValue(type=STRING_ARRAY, string_array_value=v))
    return Parameter(name, ParameterValue(type=STRING, string_value=v))


def results(rep):
    return [{"successful": r.successful, "reason": r.reason} for r in rep.results]


def get(c, *names):
    return [value(v) for v in c.call("get_parameters", names=list(names)).values]


def params_mode(dp, domain, fqn, ns):
    c = ParamClient(dp, fqn)
    events = DataReader(dp, Topic(dp, "rt/parameter_events", ParameterEvent), qos=EVENTS_QOS)
    out = {"available": c.wait_for_services()}
    lst = c.call("list_parameters", prefixes=[], depth=0).result
    out["list"] = {"names": list(lst.names), "prefixes": list(lst.prefixes)}
    out["get"] = get(c, "dwell_time_s", "wheel_names", "stale_action", "cache_size")
    out["get_undeclared"] = get(c, "dwell_time_s", "no_such_parameter")
    out["types"] = list(c.call("get_parameter_types",
                               names=["dwell_time_s", "cache_size", "no_such_parameter"]).types)
    out["describe"] = [
        {"name": d.name, "type": d.type, "read_only": d.read_only, "description": d.description,
         "constraints": d.additional_constraints,
         "float_range": [[r.from_value, r.to_value, r.step] for r in d.floating_point_range],
         "int_range": [[r.from_value, r.to_value, r.step] for r in d.integer_range]}
        for d in c.call("describe_parameters",
                        names=["dwell_time_s", "cache_size", "wheel_names"]).descriptors]
    out["set_ok"] = results(c.call("set_parameters", parameters=[param("dwell_time_s", 2.5)]))
    out["after_set"] = get(c, "dwell_time_s")
    out["set_bad"] = results(c.call("set_parameters", parameters=[
        param("dwell_time_s", -1.0), param("dwell_time_s", "soon"),
        param("wheel_names", ["a", "b"]), param("no_such_parameter", 1.0)]))
    out["after_bad"] = get(c, "dwell_time_s", "wheel_names")
    atomic = c.call("set_parameters_atomically", parameters=[
        param("hysteresis", 0.2), param("confidence_threshold", 5.0)]).result
    out["atomic_bad"] = {"successful": atomic.successful, "reason": atomic.reason}
    out["after_atomic"] = get(c, "hysteresis", "confidence_threshold")

    # Live effect on the controller: with a dwell of an hour a changed terrain is never
    # commanded; once the dwell is short again, it is.
    p = cyclone_peer.Peer(domain, ns)
    out["flat"] = p.drive_until("dry_sand/flat", timeout=20.0)
    c.call("set_parameters", parameters=[param("dwell_time_s", 3600.0)])
    out["slope_during_long_dwell"] = p.drive_until("dry_sand/slope:20", slope=20.0, timeout=2.0)
    c.call("set_parameters", parameters=[param("dwell_time_s", 0.1)])
    out["slope_after_short_dwell"] = p.drive_until("dry_sand/slope:20", slope=20.0, timeout=10.0)

    seen = []
    end = time.time() + 3.0
    while time.time() < end and not any(
            e["changed"].get("dwell_time_s") == 0.1 for e in seen):
        for e in events.take(N=100):
            if isinstance(e, ParameterEvent):
                seen.append({"node": e.node,
                             "new": {q.name: value(q.value) for q in e.new_parameters},
                             "changed": {q.name: value(q.value) for q in e.changed_parameters}})
        time.sleep(0.02)
    out["events"] = [e for e in seen if e["changed"]]
    return out


def latency_mode(dp, fqn, n):
    c = ParamClient(dp, fqn)
    ok = c.wait_for_services()
    gets, sets = [], []
    for i in range(n):
        t0 = time.perf_counter()
        c.call("get_parameters", names=["dwell_time_s"])
        gets.append((time.perf_counter() - t0) * 1e3)
        t0 = time.perf_counter()
        c.call("set_parameters", parameters=[param("dwell_time_s", 1.0 + (i % 2))])
        sets.append((time.perf_counter() - t0) * 1e3)
    pick = lambda xs, q: sorted(xs)[min(len(xs) - 1, int(q * len(xs)))]  # noqa: E731
    return {"available": ok, "n": n,
            "get_p50_ms": pick(gets, 0.5), "get_p99_ms": pick(gets, 0.99),
            "set_p50_ms": pick(sets, 0.5), "set_p99_ms": pick(sets, 0.99)}


def main():
    from cyclonedds.domain import DomainParticipant
    mode, domain, fqn = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    ns = sys.argv[4] if len(sys.argv) > 4 else ""
    dp = DomainParticipant(domain)
    if mode == "params":
        out = params_mode(dp, domain, fqn, ns)
    elif mode == "latency":
        out = latency_mode(dp, fqn, int(os.environ.get("PARAM_SAMPLES", "500")))
    else:
        raise SystemExit(f"unknown mode {mode}")
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
