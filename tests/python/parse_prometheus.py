"""Parses a Prometheus text exposition from stdin with prometheus_client's own parser and
prints it as JSON: {family: {"type": ..., "samples": [[name, labels, value], ...]}}. An
independent reader for the tests: it shares no code with aup."""
import json
import math
import sys

from prometheus_client.parser import text_string_to_metric_families


def main():
    out = {}
    for family in text_string_to_metric_families(sys.stdin.read()):
        out[family.name] = {
            "type": family.type,
            "samples": [
                [s.name, s.labels, None if math.isnan(s.value) else s.value]
                for s in family.samples
            ],
        }
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
