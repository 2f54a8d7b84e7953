#!/usr/bin/env python3
"""rosbag2 storages and folders written and read by the Python `rosbags` library (an
independent implementation), for tests/bag_storage.rs.

  write OUT_DIR STORAGE [--compress file|message] [--start-s S] [--seconds N]
      writes a rosbag2 folder (STORAGE sqlite3 or mcap; zstd FILE or MESSAGE compression if asked) with
      /terrain_class (wheel_reconfig_msgs/msg/TerrainClass, 10 Hz: dry sand, then a 20°
      slope after 6 s) and /note (std_msgs/msg/String, 1 Hz), types from OUR msg/ files;
      prints JSON {files: [...]}
  count-db3 FILE.db3   -> JSON {topic: count} from sqlite3 itself (SELECT count(*))
  read FOLDER          -> JSON {version, ros_distro, topics: {name: {type, count, qos: [..]}}}
                          read with rosbags' rosbag2 Reader
"""
import argparse
import json
import pathlib
import sqlite3
import sys

from ruamel.yaml import YAML
from rosbags.rosbag2 import CompressionFormat, CompressionMode, Reader, StoragePlugin, Writer

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from make_terrain_bag import typestore  # noqa: E402

T0_NS = 1_700_000_000_000_000_000


def write(args):
    store = typestore()
    T = store.types
    Header, Time = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"]
    Terrain, Soil, String = (T["wheel_reconfig_msgs/msg/TerrainClass"],
                             T["wheel_reconfig_msgs/msg/SoilParameters"], T["std_msgs/msg/String"])
    plugin = StoragePlugin.SQLITE3 if args.storage == "sqlite3" else StoragePlugin.MCAP
    w = Writer(pathlib.Path(args.out), version=9, storage_plugin=plugin)
    if args.compress:
        mode = CompressionMode.FILE if args.compress == "file" else CompressionMode.MESSAGE
        w.set_compression(mode, CompressionFormat.ZSTD)
    with w:
        conn = w.add_connection("/terrain_class", "wheel_reconfig_msgs/msg/TerrainClass",
                                typestore=store)
        note = w.add_connection("/note", "std_msgs/msg/String", typestore=store)
        n = int(round(args.seconds * 10))
        for i in range(n):
            t = args.start_s + i / 10
            ns = T0_NS + int(round(t * 1e9))
            hdr = Header(stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="base_link")
            soil = Soil(header=hdr, n=0.0, kc=0.0, kphi=0.0, cohesion_pa=0.0,
                        friction_angle_deg=0.0, shear_modulus_m=0.0, unit_weight_n_m3=0.0)
            msg = Terrain(header=hdr, soil="dry_sand", confidence=0.9,
                          slope_deg=20.0 if t >= 6 else 0.0, obstacle_height_m=0.0,
                          has_soil_parameters=False, soil_parameters=soil)
            w.write(conn, ns, store.serialize_cdr(msg, "wheel_reconfig_msgs/msg/TerrainClass"))
            if i % 10 == 0:
                w.write(note, ns, store.serialize_cdr(String(data=f"t={t:.1f}"),
                                                      "std_msgs/msg/String"))
    files = sorted(p.name for p in pathlib.Path(args.out).iterdir())
    print(json.dumps({"files": files}))


def count_db3(args):
    db = sqlite3.connect(f"file:{args.file}?mode=ro", uri=True)
    rows = db.execute("SELECT topics.name, (SELECT count(*) FROM messages "
                      "WHERE messages.topic_id = topics.id) FROM topics").fetchall()
    print(json.dumps({name: n for name, n in rows}))


def read(args):
    with Reader(pathlib.Path(args.folder)) as r:
        topics = {}
        for c in r.connections:
            topics[c.topic] = {"type": c.msgtype, "count": 0,
                               "qos": [{"history": q.history.name.lower(), "depth": q.depth,
                                        "reliability": q.reliability.name.lower(),
                                        "durability": q.durability.name.lower()}
                                       for q in c.ext.offered_qos_profiles]}
        for c, _t, _raw in r.messages():
            topics[c.topic]["count"] += 1
        doc = YAML(typ="safe").load((pathlib.Path(args.folder) / "metadata.yaml").read_text())
        print(json.dumps({"version": doc["rosbag2_bagfile_information"]["version"],
                          "ros_distro": r.ros_distro,
                          "message_count": r.message_count, "topics": topics}))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    w = sub.add_parser("write")
    w.add_argument("out")
    w.add_argument("storage", choices=["sqlite3", "mcap"])
    w.add_argument("--compress", choices=["file", "message"])
    w.add_argument("--start-s", type=float, default=0.0)
    w.add_argument("--seconds", type=float, default=12.0)
    c = sub.add_parser("count-db3")
    c.add_argument("file")
    r = sub.add_parser("read")
    r.add_argument("folder")
    args = ap.parse_args()
    {"write": write, "count-db3": count_db3, "read": read}[args.cmd](args)


if __name__ == "__main__":
    main()
