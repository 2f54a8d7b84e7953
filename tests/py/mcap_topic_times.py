#!/usr/bin/env python3
"""Log times per topic of an MCAP file, read with the Python `mcap` package (an independent
reader): prints JSON {"topics": {name: [log_time_ns, ...]}, "summary": bool}."""
import json
import sys

from mcap.reader import make_reader


def main():
    with open(sys.argv[1], "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary() is not None
        topics = {}
        for _schema, channel, message in reader.iter_messages(log_time_order=True):
            topics.setdefault(channel.topic, []).append(message.log_time)
    print(json.dumps({"topics": topics, "summary": summary}))


if __name__ == "__main__":
    main()
