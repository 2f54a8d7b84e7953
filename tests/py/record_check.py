#!/usr/bin/env python3
"""Reads a recorded bag with independent readers for tests/record_dds.rs and tests/bag_split.rs.

  record_check.py PATH [--counts]   (a .mcap file or a rosbag2 folder; --counts: no decoding)

Prints JSON: {"mcap": {topic: {type, schema_encoding, qos, payloads: [hex], decoded: [..]}},
"rosbags": {topic: {type, count, qos: [..], decoded: [..]}}, "files": [..]}. The `mcap`
part reads every .mcap file (in name order) with the `mcap` reader and decodes with
`mcap-ros2-support`; the `rosbags` part opens the path with rosbags' AnyReader, using the
types the bag's own schemas define.
"""
import json
import pathlib
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader


def plain(v):
    if hasattr(v, "__slots__") or hasattr(v, "__dataclass_fields__"):
        names = getattr(v, "__slots__", None) or list(v.__dataclass_fields__)
        return {k: plain(getattr(v, k)) for k in names if k != "__msgtype__"}
    if hasattr(v, "tolist"):
        return v.tolist()
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, bytes):
        return list(v)
    return v


COUNTS = "--counts" in sys.argv


def read_mcap(files):
    out = {}
    factory = DecoderFactory()
    decoders = {}
    for path in files:
        with open(path, "rb") as f:
            reader = make_reader(f)
            summary = reader.get_summary()
            for ch in summary.channels.values():
                sc = summary.schemas[ch.schema_id]
                t = out.setdefault(ch.topic, {"type": sc.name, "schema_encoding": sc.encoding,
                                              "qos": ch.metadata.get("offered_qos_profiles", ""),
                                              "payloads": [], "decoded": [], "log_times": []})
                t.setdefault("files", []).append(pathlib.Path(path).name)
            for schema, ch, msg in reader.iter_messages(log_time_order=True):
                t = out[ch.topic]
                t["payloads"].append(msg.data.hex())
                t["log_times"].append(msg.log_time)
                if COUNTS:
                    continue
                key = (path, schema.id)
                if key not in decoders:
                    decoders[key] = factory.decoder_for(ch.message_encoding, schema)
                t["decoded"].append(plain(decoders[key](msg.data)))
    return out


def read_rosbags(path):
    out = {}
    with AnyReader([path]) as reader:
        for c in reader.connections:
            qos = getattr(c.ext, "offered_qos_profiles", "")
            out.setdefault(c.topic, {"type": c.msgtype, "count": 0, "qos": str(qos), "decoded": []})
        for c, _t, raw in reader.messages():
            t = out[c.topic]
            t["count"] += 1
            if COUNTS:
                continue
            t["decoded"].append(plain(reader.deserialize(raw, c.msgtype)))
    return out


def main():
    path = pathlib.Path(sys.argv[1])
    files = sorted(path.glob("*.mcap"), key=lambda f: int(f.stem.rsplit("_", 1)[-1])) if path.is_dir() else [path]
    result = {"files": [f.name for f in files], "mcap": read_mcap(files)}
    result["rosbags"] = read_rosbags(path)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
