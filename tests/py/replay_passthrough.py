#!/usr/bin/env python3
"""Pass-through check for tests/replay_thirdparty.rs with the Python `mcap` reader:
usage: replay_passthrough.py IN.mcap OUT.mcap -> JSON {topic: {"in": n, "out": n,
"identical": bool, "schema_same": bool}} for every channel of IN (payload bytes, log and
publish times, in log-time order)."""
import json
import sys

from mcap.reader import make_reader


def load(path):
    with open(path, "rb") as f:
        r = make_reader(f)
        s = r.get_summary()
        msgs, schemas = {}, {}
        for ch in s.channels.values():
            msgs.setdefault(ch.topic, [])
            sc = s.schemas.get(ch.schema_id)
            schemas[ch.topic] = (sc.name, bytes(sc.data)) if sc else None
        for _s, ch, m in r.iter_messages(log_time_order=True):
            msgs[ch.topic].append((m.log_time, m.publish_time, bytes(m.data)))
    return msgs, schemas


def main():
    a, sa = load(sys.argv[1])
    b, sb = load(sys.argv[2])
    out = {t: {"in": len(v), "out": len(b.get(t, [])), "identical": v == b.get(t),
               "schema_same": sa[t] == sb.get(t)} for t, v in a.items()}
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
