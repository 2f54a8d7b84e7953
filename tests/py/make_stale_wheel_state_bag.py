#!/usr/bin/env python3
"""Writes a rosbag2 MCAP bag with the Python `rosbags` writer: the terrain segments of
make_terrain_bag.py plus a recorded /wheel_state (50 Hz, six wheels) that stays at one radius
and zero wheel speed whatever the terrain asks for: feedback from a rover that did not follow.

usage: make_stale_wheel_state_bag.py OUT_DIR SEGMENTS_JSON [--radius M] [--rate HZ]
"""
import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from make_terrain_bag import T0_NS, typestore  # noqa: E402

from rosbags.rosbag2 import StoragePlugin, Writer  # noqa: E402

NAMES = ["front_left", "middle_left", "rear_left", "front_right", "middle_right", "rear_right"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("segments")
    ap.add_argument("--radius", type=float, default=0.15)
    ap.add_argument("--rate", type=float, default=10.0)
    ap.add_argument("--ws-rate", type=float, default=50.0)
    args = ap.parse_args()
    segments = json.loads(args.segments)
    store = typestore()
    T = store.types
    Header, Time = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"]
    Terrain, Soil = T["wheel_reconfig_msgs/msg/TerrainClass"], T["wheel_reconfig_msgs/msg/SoilParameters"]
    WheelState = T["wheel_reconfig_msgs/msg/WheelState"]
    import numpy as np

    end = segments[-1]["until_s"]
    events = [(i / args.rate, "t") for i in range(int(round(end * args.rate)) + 1)]
    events += [(i / args.ws_rate, "w") for i in range(int(round(end * args.ws_rate)) + 1)]
    events.sort()
    with Writer(pathlib.Path(args.out), version=8, storage_plugin=StoragePlugin.MCAP) as w:
        tc = w.add_connection("/terrain_class", "wheel_reconfig_msgs/msg/TerrainClass", typestore=store)
        wc = w.add_connection("/wheel_state", "wheel_reconfig_msgs/msg/WheelState", typestore=store)
        for t, kind in events:
            ns = T0_NS + int(round(t * 1e9))
            hdr = Header(stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="base_link")
            if kind == "t":
                seg = next((s for s in segments if t < s["until_s"]), segments[-1])
                soil = Soil(header=hdr, n=0.0, kc=0.0, kphi=0.0, cohesion_pa=0.0,
                            friction_angle_deg=0.0, shear_modulus_m=0.0, unit_weight_n_m3=0.0)
                msg = Terrain(header=hdr, soil=seg["soil"], confidence=float(seg.get("confidence", 0.9)),
                              slope_deg=float(seg.get("slope_deg", 0.0)),
                              obstacle_height_m=float(seg.get("obstacle_height_m", 0.0)),
                              has_soil_parameters=False, soil_parameters=soil)
                w.write(tc, ns, store.serialize_cdr(msg, "wheel_reconfig_msgs/msg/TerrainClass"))
            else:
                n = len(NAMES)
                width = 0.35 - args.radius
                msg = WheelState(header=hdr, name=NAMES,
                                 radius_m=np.full(n, args.radius), width_m=np.full(n, width),
                                 angular_velocity_rad_s=np.zeros(n), motor_current_a=np.zeros(n),
                                 duty_cycle=np.zeros(n), actuator_status=np.zeros(n, dtype=np.uint8))
                w.write(wc, ns, store.serialize_cdr(msg, "wheel_reconfig_msgs/msg/WheelState"))


if __name__ == "__main__":
    main()
