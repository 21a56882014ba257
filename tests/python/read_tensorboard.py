"""Reads a run's TensorBoard event files with TensorBoard's own loader (EventAccumulator) and
prints every scalar and text as JSON: {"scalars": {tag: [[step, value], ...]}, "texts": {tag:
[[step, text], ...]}}. An independent reader for the tests: it shares no code with aup."""
import json
import math
import sys

from tensorboard.backend.event_processing.event_accumulator import EventAccumulator


def main(log_dir):
    # 0: keep every event (the default samples scalars down to 10,000 per tag).
    acc = EventAccumulator(log_dir, size_guidance={"scalars": 0, "tensors": 0})
    acc.Reload()
    tags = acc.Tags()
    scalars = {
        tag: [[e.step, None if math.isnan(e.value) else e.value] for e in acc.Scalars(tag)]
        for tag in tags["scalars"]
    }
    texts = {
        tag: [[e.step, e.tensor_proto.string_val[0].decode()] for e in acc.Tensors(tag)]
        for tag in tags["tensors"]
    }
    json.dump({"scalars": scalars, "texts": texts}, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1])
