#!/usr/bin/env python3
"""Decodes a replay output bag with two independent readers (Python `rosbags` AnyReader and
`mcap` + `mcap-ros2-support`) for tests/replay_*.rs.

usage: replay_check.py OUT.mcap  -> JSON {rosbags: {topic: count}, mcap: {topic: count},
  plant_state: [{t, time_s, cg_y_m, slip: [..], pivot_b_x_m, radius_m}] (from rosbags),
  plant_state_mcap: same from mcap_ros2, reconfig: [{t, radius_m, source}]}
"""
import json
import pathlib
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cdr_compare import typestore  # noqa: E402


def plant_row(t, m):
    return {"t": t, "time_s": m.time_s, "cg_y_m": m.cg_y_m, "slip": [float(s) for s in m.slip],
            "pivot_b_x_m": m.pivot_b_x_m, "radius_m": m.radius_m, "energy_j": m.energy_j,
            "wheel_name": list(m.wheel_name)}


def main():
    path = pathlib.Path(sys.argv[1])
    out = {"rosbags": {}, "mcap": {}, "plant_state": [], "plant_state_mcap": [], "reconfig": []}
    t0 = None
    with AnyReader([path], default_typestore=typestore()) as r:
        for conn, t, raw in r.messages():
            t0 = t if t0 is None else t0
            out["rosbags"][conn.topic] = out["rosbags"].get(conn.topic, 0) + 1
            if conn.topic.endswith("/plant_state"):
                out["plant_state"].append(plant_row(t, r.deserialize(raw, conn.msgtype)))
            elif conn.topic.endswith("replay/wheel_reconfig"):
                m = r.deserialize(raw, conn.msgtype)
                out["reconfig"].append({"t": t, "radius_m": [float(x) for x in m.radius_m],
                                        "source": int(m.source)})
        for c in r.connections:
            out["rosbags"].setdefault(c.topic, 0)
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for ch in reader.get_summary().channels.values():
            out["mcap"].setdefault(ch.topic, 0)
        for _s, ch, msg, dec in reader.iter_decoded_messages(log_time_order=True):
            out["mcap"][ch.topic] += 1
            if ch.topic.endswith("/plant_state"):
                out["plant_state_mcap"].append(plant_row(msg.log_time, dec))
    out["t0"] = t0
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
