"""The Python side of bench/managed/run.sh: delta19 along the trajectory of trajectory.h through the
binding (a step: set_drive_values and solve; a batch of 100: solve_batch_poses, drives in and poses
out as arrays), as native_steps.c does through kj.h. Prints "python CASE median_us p99_us" lines.
Usage: managed_bench.py DELTA19_JSON (with kinematic_joints importable and its library found)."""
import math
import sys
import time

import numpy

import kinematic_joints as kj

DRIVES, WARMUP, STEPS, BATCH, BATCH_WARMUP, BATCH_STEPS = 4, 200, 2000, 100, 10, 200
TURN = 6.283185307179586


def drive_offsets(step, phases):
    """trajectory.h's kjm_drive_offset for every drive (columns) of every phase (rows)."""
    phases = numpy.asarray(phases, dtype=float)[:, None]
    drive = numpy.arange(DRIVES)[None, :]
    arms = 20.0 * numpy.sin(TURN * step / 200.0 + TURN * drive / 3.0 + 0.1 * phases)
    tool = 90.0 * numpy.sin(TURN * step / 400.0 + 0.1 * phases)
    return numpy.where(drive == 3, tool, arms)


def report(name, samples):
    samples = sorted(samples)
    print(f"python {name} {samples[len(samples) // 2]:.3f} {samples[int(0.99 * (len(samples) - 1))]:.3f}")


def load(text):
    m = kj.Mechanism.from_json(text)
    joints = m.active_joints()
    assert len(joints) == DRIVES, joints
    return m, joints, numpy.array([m.joint_value(j) for j in joints])


def main(path):
    text = open(path).read()
    m, joints, start = load(text)
    samples = []
    for k in range(WARMUP + STEPS):
        t0 = time.perf_counter_ns()
        values = [start[i] + (90.0 * math.sin(TURN * k / 400.0) if i == 3 else 20.0 * math.sin(TURN * k / 200.0 + TURN * i / 3.0))
                  for i in range(DRIVES)]  # the offsets for phase 0, as a caller's own numbers
        m.set_drive_values(joints, values)
        r = m.solve()
        t1 = time.perf_counter_ns()
        assert r.converged, k
        if k >= WARMUP:
            samples.append((t1 - t0) / 1000.0)
    report("delta19_step", samples)

    loaded = [load(text) for _ in range(BATCH)]
    mechanisms = [l[0] for l in loaded]
    starts = numpy.array([l[2] for l in loaded])
    for threads in (1, 2):
        samples = []
        for k in range(BATCH_WARMUP + BATCH_STEPS):
            t0 = time.perf_counter_ns()
            poses, converged = kj.solve_batch_poses(mechanisms, starts + drive_offsets(k, range(BATCH)), threads=threads)
            t1 = time.perf_counter_ns()
            assert converged.all() and poses.shape == (BATCH, mechanisms[0].body_count, 7)
            if k >= BATCH_WARMUP:
                samples.append((t1 - t0) / 1000.0)
        report("batch100_1_thread" if threads == 1 else "batch100_2_threads", samples)


if __name__ == "__main__":
    main(sys.argv[1])
