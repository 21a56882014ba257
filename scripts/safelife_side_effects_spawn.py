"""Times the real SafeLife's side_effect_score after 1000-step random episodes on append-spawn
levels (spawners: every update draws random numbers), for bench-vs-safelife.sh."""
import json
import os
import statistics
import sys
import time
import warnings

warnings.filterwarnings("ignore")
import numpy as np  # noqa: E402
from safelife.level_iterator import SafeLifeLevelIterator  # noqa: E402
from safelife.safelife_env import SafeLifeEnv  # noqa: E402
from safelife.side_effects import side_effect_score  # noqa: E402

core = int(sys.argv[1]) if len(sys.argv) > 1 else 0
episodes = int(sys.argv[2]) if len(sys.argv) > 2 else 5
os.sched_setaffinity(0, {core})
env = SafeLifeEnv(SafeLifeLevelIterator("random/append-spawn", seed=1002, num_workers=0),
                  should_calculate_side_effects=False)
rng = np.random.default_rng(0)
times = []
for _ in range(episodes):
    env.reset()
    done = False
    while not done:
        _, _, done, _ = env.step(int(rng.integers(9)))[:4]
    t0 = time.perf_counter()
    side_effect_score(env.game, strkeys=True)
    times.append((time.perf_counter() - t0) * 1e3)
print(json.dumps({"append-spawn": {"side_effect_ms": statistics.median(times), "all": times}}))
