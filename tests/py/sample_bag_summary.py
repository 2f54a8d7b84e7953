"""Summarises bags with the rosbags AnyReader (types from each bag's own ros2msg schemas):
per-topic message counts, types, first/last log time, and whether every message
deserializes. Usage: sample_bag_summary.py BAG.mcap [...] -> one JSON object on stdout."""
import json
import pathlib
import sys

from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


def summary(path):
    out = {"topics": {}, "first_ns": None, "last_ns": None, "decoded": 0}
    with AnyReader([pathlib.Path(path)], default_typestore=get_typestore(Stores.EMPTY)) as r:
        for c in r.connections:
            out["topics"].setdefault(c.topic, {"type": c.msgtype, "count": 0})
        for conn, t, raw in r.messages():
            r.deserialize(raw, conn.msgtype)
            out["decoded"] += 1
            out["topics"][conn.topic]["count"] += 1
            out["first_ns"] = t if out["first_ns"] is None else min(out["first_ns"], t)
            out["last_ns"] = t if out["last_ns"] is None else max(out["last_ns"], t)
    return out


if __name__ == "__main__":
    print(json.dumps({p: summary(p) for p in sys.argv[1:]}))
