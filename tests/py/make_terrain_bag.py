#!/usr/bin/env python3
"""Writes a rosbag2 MCAP bag with the Python `rosbags` writer from OUR .msg files, for the
replay tests (an independent writer feeding our replay).

usage: make_terrain_bag.py OUT_DIR SEGMENTS_JSON [--rate HZ] [--topic T] [--wheel-state]
SEGMENTS_JSON: [{"until_s": 6, "soil": "dry_sand", "slope_deg": 0, "obstacle_height_m": 0,
"confidence": 0.9, "params": {"n": 1.1, ...}}, ...] ("params": estimated soil parameters,
sets has_soil_parameters); messages at RATE Hz (default 10) from t = 0 until the last until_s.
"""
import argparse
import json
import pathlib

from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

ROOT = pathlib.Path(__file__).resolve().parents[2]
T0_NS = 1_700_000_000_000_000_000


def typestore():
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for path in sorted((ROOT / "msg" / "msg").glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(), f"wheel_reconfig_msgs/msg/{path.stem}"))
    store.register(types)
    return store


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("segments")
    ap.add_argument("--rate", type=float, default=10.0)
    ap.add_argument("--topic", default="/terrain_class")
    args = ap.parse_args()
    segments = json.loads(args.segments)
    store = typestore()
    T = store.types
    Header = T["std_msgs/msg/Header"]
    Time = T["builtin_interfaces/msg/Time"]
    Terrain = T["wheel_reconfig_msgs/msg/TerrainClass"]
    Soil = T["wheel_reconfig_msgs/msg/SoilParameters"]
    String = T["std_msgs/msg/String"]
    end = segments[-1]["until_s"]
    n = int(round(end * args.rate))
    with Writer(pathlib.Path(args.out), version=8, storage_plugin=StoragePlugin.MCAP) as w:
        conn = w.add_connection(args.topic, "wheel_reconfig_msgs/msg/TerrainClass", typestore=store)
        note = w.add_connection("/note", "std_msgs/msg/String", typestore=store)
        for i in range(n + 1):
            t = i / args.rate
            seg = next((s for s in segments if t < s["until_s"]), segments[-1])
            ns = T0_NS + int(round(t * 1e9))
            hdr = Header(stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="base_link")
            p = seg.get("params", {})
            soil = Soil(header=hdr, n=float(p.get("n", 0.0)), kc=float(p.get("kc", 0.0)),
                        kphi=float(p.get("kphi", 0.0)), cohesion_pa=float(p.get("cohesion_pa", 0.0)),
                        friction_angle_deg=float(p.get("friction_angle_deg", 0.0)),
                        shear_modulus_m=float(p.get("shear_modulus_m", 0.0)),
                        unit_weight_n_m3=float(p.get("unit_weight_n_m3", 0.0)))
            msg = Terrain(header=hdr, soil=seg["soil"], confidence=float(seg.get("confidence", 0.9)),
                          slope_deg=float(seg.get("slope_deg", 0.0)),
                          obstacle_height_m=float(seg.get("obstacle_height_m", 0.0)),
                          has_soil_parameters="params" in seg, soil_parameters=soil)
            w.write(conn, ns, store.serialize_cdr(msg, "wheel_reconfig_msgs/msg/TerrainClass"))
            if i % 10 == 0:
                w.write(note, ns, store.serialize_cdr(String(data=f"t={t:.1f}"), "std_msgs/msg/String"))


if __name__ == "__main__":
    main()
