#!/usr/bin/env python3
"""Independent bag checks for tests/bag_io.rs, using the Python `mcap`, `mcap-ros2-support`
and `rosbags` packages.

  summary BAG.mcap            -> JSON {topics: {name: {type, encoding, count}}, log_times, ...}
  read-ours BAG.mcap EXPECTED -> decodes BAG with rosbags AnyReader and with mcap_ros2, and
                                 compares every message with EXPECTED (JSON list of
                                 {topic, log_time_ns, value}); prints JSON {ok, ...}
  write-rosbags DIR EXPECTED  -> writes EXPECTED with the rosbags rosbag2 writer (MCAP storage),
                                 types registered from OUR msg/msg/*.msg files
"""
import json
import math
import pathlib
import sys

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cdr_compare import build, typestore  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def summary(path):
    with open(path, "rb") as f:
        reader = make_reader(f)
        s = reader.get_summary()
        header = reader.get_header()
        topics = {}
        for ch in s.channels.values():
            sc = s.schemas.get(ch.schema_id)
            topics[ch.topic] = {"type": sc.name if sc else "", "encoding": ch.message_encoding,
                                "count": 0, "qos": ch.metadata.get("offered_qos_profiles", "")}
        times = []
        for _schema, ch, msg in reader.iter_messages(log_time_order=True):
            topics[ch.topic]["count"] += 1
            times.append(msg.log_time)
        comp = sorted({c.compression or "none" for c in s.chunk_indexes})
        stats = s.statistics.message_count if s.statistics else None
        chunks = len(s.chunk_indexes)
        # Every chunk that holds messages has message indexes (a chunk may hold only schemas).
        indexed = all(c.message_index_offsets or c.message_end_time == 0 for c in s.chunk_indexes)
    return {"profile": header.profile, "topics": topics, "log_times": times,
            "compression": comp, "message_count": len(times), "statistics_message_count": stats,
            "chunk_count": chunks, "message_indexes": indexed}


def same(a, b, where):
    """Compares a decoded ROS value (rosbags or mcap_ros2 object) with expected JSON."""
    if isinstance(b, dict):
        for k, v in b.items():
            same(getattr(a, k), v, f"{where}.{k}")
        return
    if isinstance(b, list):
        a = list(a)
        if len(a) != len(b):
            raise AssertionError(f"{where}: length {len(a)} != {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{where}[{i}]")
        return
    if isinstance(b, bool):
        if bool(a) != b:
            raise AssertionError(f"{where}: {a!r} != {b!r}")
        return
    if isinstance(b, float):
        if isinstance(a, np.floating) and a.dtype == np.float32 or type(a).__name__ == "float32":
            b = float(np.float32(b))
        if not (float(a) == b or (math.isnan(b) and math.isnan(float(a)))):
            raise AssertionError(f"{where}: {a!r} != {b!r}")
        return
    if isinstance(b, int) and isinstance(a, (bytes, bytearray)):
        raise AssertionError(f"{where}: bytes")
    if a != b and not (isinstance(b, int) and int(a) == b):
        raise AssertionError(f"{where}: {a!r} != {b!r}")


def read_ours(path, expected_path):
    expected = json.loads(pathlib.Path(expected_path).read_text())
    # 1. rosbags AnyReader, types taken from the bag's own ros2msg schemas.
    got = []
    with AnyReader([pathlib.Path(path)], default_typestore=get_typestore(Stores.EMPTY)) as r:
        qos = {c.topic: len(c.ext.offered_qos_profiles) for c in r.connections}
        for conn, t, raw in r.messages():
            got.append((conn.topic, t, r.deserialize(raw, conn.msgtype)))
    if len(got) != len(expected):
        raise AssertionError(f"rosbags read {len(got)} messages, expected {len(expected)}")
    for i, ((topic, t, msg), e) in enumerate(zip(got, expected)):
        if topic != e["topic"] or t != e["log_time_ns"]:
            raise AssertionError(f"rosbags message {i}: {topic}@{t} != {e['topic']}@{e['log_time_ns']}")
        same(msg, e["value"], f"rosbags[{i}] {topic}")
    # 2. mcap + mcap_ros2 decoder (parses our 80-'=' schema text itself), log-time order.
    n = 0
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        profile = reader.get_header().profile
        for (schema, ch, msg, dec), e in zip(reader.iter_decoded_messages(log_time_order=True), expected):
            if ch.topic != e["topic"] or msg.log_time != e["log_time_ns"]:
                raise AssertionError(f"mcap message {n}: {ch.topic} != {e['topic']}")
            if schema.encoding != "ros2msg" or ch.message_encoding != "cdr":
                raise AssertionError("encodings")
            same(dec, e["value"], f"mcap_ros2[{n}] {ch.topic}")
            n += 1
        meta = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    if n != len(expected):
        raise AssertionError(f"mcap_ros2 read {n} messages")
    return {"ok": True, "profile": profile, "qos_profiles": qos, "metadata": meta}


def write_rosbags(out_dir, expected_path):
    expected = json.loads(pathlib.Path(expected_path).read_text())
    store = typestore()
    conns = {}
    with Writer(pathlib.Path(out_dir), version=9, storage_plugin=StoragePlugin.MCAP) as w:
        for e in expected:
            if e["topic"] not in conns:
                conns[e["topic"]] = w.add_connection(e["topic"], e["type"], typestore=store)
            msg = build(store, e["type"], e["value"])
            w.write(conns[e["topic"]], e["log_time_ns"], store.serialize_cdr(msg, e["type"]))
    return {"ok": True}


def main():
    cmd = sys.argv[1]
    if cmd == "summary":
        out = summary(sys.argv[2])
    elif cmd == "read-ours":
        out = read_ours(sys.argv[2], sys.argv[3])
    elif cmd == "write-rosbags":
        out = write_rosbags(sys.argv[2], sys.argv[3])
    else:
        raise SystemExit(f"unknown command {cmd}")
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
