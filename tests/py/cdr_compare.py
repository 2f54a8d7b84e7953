#!/usr/bin/env python3
"""Independent CDR encoder for tests/msgs_cdr.rs, built on the Python `rosbags` library.

Reads a JSON list of {"type": "pkg/msg/Type", "value": {...}} on stdin, encodes every value
with rosbags' `serialize_cdr` and prints a JSON list of {"type", "hex"}.  Our own
`wheel_reconfig_msgs` types are registered from OUR .msg files (msg/msg/*.msg); the standard
types (std_msgs, builtin_interfaces, diagnostic_msgs, rosgraph_msgs) come from rosbags' own
ROS 2 Jazzy store, so they check our Rust definitions against the real ones.
"""
import json
import pathlib
import sys

import numpy as np
from rosbags.typesys import Stores, get_typestore, get_types_from_msg
from rosbags.typesys.base import Nodetype

ROOT = pathlib.Path(__file__).resolve().parents[2]
NUMPY = {
    "bool": np.bool_, "byte": np.uint8, "char": np.uint8, "octet": np.uint8,
    "int8": np.int8, "uint8": np.uint8, "int16": np.int16, "uint16": np.uint16,
    "int32": np.int32, "uint32": np.uint32, "int64": np.int64, "uint64": np.uint64,
    "float32": np.float32, "float64": np.float64,
}


def typestore():
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for path in sorted((ROOT / "msg" / "msg").glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(), f"wheel_reconfig_msgs/msg/{path.stem}"))
    store.register(types)
    return store


def build(store, typename, value):
    _consts, fields = store.fielddefs[typename]
    cls = store.types[typename]
    kwargs = {}
    for name, (kind, detail) in fields:
        kwargs[name] = build_field(store, kind, detail, value[name])
    return cls(**kwargs)


def build_field(store, kind, detail, value):
    kind = Nodetype(kind)
    if kind == Nodetype.BASE:
        base = detail[0]
        if base == "string":
            return value
        if base == "bool":
            return bool(value)
        return NUMPY[base](value).item()
    if kind == Nodetype.NAME:
        return build(store, detail, value)
    # ARRAY (3) or SEQUENCE (4): detail = ((kind, detail), count)
    (ekind, edetail), _count = detail
    if Nodetype(ekind) == Nodetype.BASE and edetail[0] != "string":
        return np.array(value, dtype=NUMPY[edetail[0]])
    return [build_field(store, ekind, edetail, v) for v in value]


def main():
    store = typestore()
    out = []
    for item in json.load(sys.stdin):
        msg = build(store, item["type"], item["value"])
        raw = store.serialize_cdr(msg, item["type"])
        out.append({"type": item["type"], "hex": bytes(raw).hex()})
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
