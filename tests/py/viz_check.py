#!/usr/bin/env python3
"""Checks a replay's output bag for tests/replay_viz.rs with the `mcap` reader and
`mcap-ros2-support` (no code of ours):

  viz_check.py OUT.mcap LAYOUT.json

Prints JSON: per /replay/markers message the wheel cylinders' sizes next to the same-time
/replay/plant_state radius and width and the latest /replay/wheel_state radius before it;
per /tf message base_link's translation next to the plant state's centre of gravity; and
for every message path in the Foxglove layout whether its topic is in the bag and the path
resolves on a decoded message.
"""
import json
import re
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def resolve(msg, path):
    """`a.b[2].c` on a decoded message; raises if a part is missing."""
    v = msg
    for part in path.split("."):
        m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?", part)
        if not m:
            raise KeyError(part)
        v = getattr(v, m.group(1))
        if m.group(2) is not None:
            v = v[int(m.group(2))]
    return v


def main():
    bag, layout_path = sys.argv[1], sys.argv[2]
    layout = json.load(open(layout_path))
    paths = []
    for cfg in layout["configById"].values():
        for p in cfg.get("paths", []):
            paths.append(p["value"])
    topics3d = [t for cfg in layout["configById"].values() for t in cfg.get("topics", {})]

    plant = {}
    wheel_state = []
    markers = []
    tfs = []
    first = {}
    with open(bag, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        channels = {c.topic: c for c in reader.get_summary().channels.values()}
        schemas = reader.get_summary().schemas
        for _schema, ch, msg, dec in reader.iter_decoded_messages(log_time_order=True):
            t = msg.log_time
            first.setdefault(ch.topic, dec)
            if ch.topic == "/replay/plant_state":
                plant[t] = dec
            elif ch.topic == "/replay/wheel_state":
                wheel_state.append((t, list(dec.radius_m)))
            elif ch.topic == "/replay/markers":
                markers.append((t, dec))
            elif ch.topic == "/tf":
                tfs.append((t, dec))
    out = {"markers": [], "tf": [], "layout": [], "types": {
        t: schemas[c.schema_id].name for t, c in channels.items()}}
    ws_i = 0
    for t, m in markers:
        while ws_i + 1 < len(wheel_state) and wheel_state[ws_i + 1][0] <= t:
            ws_i += 1
        ws = wheel_state[ws_i] if wheel_state and wheel_state[ws_i][0] <= t else None
        p = plant.get(t)
        wheels = [w for w in m.markers if w.ns == "wheels"]
        out["markers"].append({
            "t": t,
            "types": sorted({w.type for w in wheels}),
            "diameters": [[w.scale.x, w.scale.y] for w in wheels],
            "widths": [w.scale.z for w in wheels],
            "namespaces": sorted({x.ns for x in m.markers}),
            "plant_radius": p.radius_m if p else None,
            "plant_width": p.width_m if p else None,
            "wheel_state_t": ws[0] if ws else None,
            "wheel_state_radius": ws[1] if ws else None,
        })
    for t, m in tfs:
        p = plant.get(t)
        base = [x for x in m.transforms if x.child_frame_id == "base_link"][0]
        out["tf"].append({
            "t": t, "frames": [x.child_frame_id for x in m.transforms],
            "base": [base.transform.translation.x, base.transform.translation.y,
                     base.transform.translation.z],
            "cg": [p.cg_x_m, p.cg_y_m] if p else None,
        })
    for path in paths:
        topic = next((t for t in sorted(channels, key=len, reverse=True)
                      if path.startswith(t + ".")), None)
        ok = False
        if topic is not None and topic in first:
            try:
                resolve(first[topic], path[len(topic) + 1:])
                ok = True
            except (AttributeError, IndexError, KeyError):
                ok = False
        out["layout"].append({"path": path, "topic": topic, "resolves": ok})
    out["layout_3d_topics"] = {t: t in channels for t in topics3d}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
