"""An independent reader of aup's MCAP recordings: the PyPI `mcap` and `mcap-protobuf-support`
packages decode every message of every channel (protobuf from the file's embedded descriptor
set, JSON as JSON) and print what they found as one JSON object."""

import json
import sys

from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory


class JsonDecoderFactory(McapDecoderFactory):
    """Decodes `json` channels (the mcap package ships no JSON decoder)."""

    def decoder_for(self, message_encoding, schema):
        if message_encoding != "json":
            return None
        return lambda data: json.loads(data)


def main(paths):
    out = {"channels": {}, "schemas": {}, "episodes": [], "metadata": {}, "images": 0}
    for path in paths:
        with open(path, "rb") as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory(), JsonDecoderFactory()])
            for record in reader.iter_metadata():
                out["metadata"] = dict(record.metadata)
            for schema, channel, message, decoded in reader.iter_decoded_messages():
                topic = channel.topic
                out["channels"][topic] = out["channels"].get(topic, 0) + 1
                out["schemas"][topic] = [schema.name, schema.encoding, channel.message_encoding]
                if topic == "/episode":
                    e = decoded.episode
                    out["episodes"].append({
                        "id": f"{decoded.actor_slot}/{decoded.incarnation}/{e.episode_index}",
                        "length": e.length,
                        "raw_reward": e.raw_reward,
                        "side_effects": e.side_effects,
                        "actions": len(e.trace.actions),
                        "boards": len(e.trace.boards),
                    })
                elif topic == "/board":
                    assert decoded.encoding == "rgb8", decoded.encoding
                    assert len(decoded.data) == decoded.step * decoded.height
                    out["images"] += 1
                elif topic == "/step":
                    assert "action" in decoded and "reward" in decoded, decoded
    print(json.dumps(out))


if __name__ == "__main__":
    main(sys.argv[1:])
