#!/usr/bin/python3
"""Writes tests/fuzz/seeds/qp/*.bin: the QP harness's seeds. Its generator (qp_fuzzer.cpp) reads the first byte
as the mode (bits 0-2 all set: special values; bits 3-4 all set: scaled by a power of two) and any bytes after it
as a problem, so a seed is a mode byte and fixed pseudo-random bytes. Deterministic: rerunning rewrites the same files."""
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = {"well_scaled": 0x00, "scaled": 0x18, "special": 0x07, "scaled_special": 0x1F}
os.makedirs(os.path.join(HERE, "seeds", "qp"), exist_ok=True)
for k, (name, mode) in enumerate(sorted(SEEDS.items())):
    rng = random.Random(k)
    data = bytes([mode]) + bytes(rng.randrange(256) for _ in range(700))
    with open(os.path.join(HERE, "seeds", "qp", name + ".bin"), "wb") as f:
        f.write(data)
