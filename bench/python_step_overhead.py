#!/usr/bin/python3
"""bench/python_step_overhead.py: CPU time of one Python sim.step() of the GRM (samples/grm/grm_rigid_joints.yaml,
1 ms step, 1000 steps to 1 s), to compare with the C++ Simulation::step() of bench/bench_simulation_step.cpp on the
same model. Each repetition steps a fresh simulation through its 1 s; prints the median per step over REPS (5).

  PYTHONPATH=build/python /usr/bin/python3 bench/python_step_overhead.py [REPS]
"""
import os
import statistics
import sys
import time

import rodforge

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
MODEL = os.path.join(SOURCE, "samples", "grm", "grm_rigid_joints.yaml")


def one_second():
    sim = rodforge.Simulation(MODEL)
    step = sim.step
    steps = 0
    t0 = time.process_time()
    while step():
        steps += 1
    return (time.process_time() - t0) / steps, steps


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    one_second()  # warm-up: imports, caches
    per_step = []
    for _ in range(reps):
        t, steps = one_second()
        per_step.append(t)
    print(f"python step(): {steps} steps, median {1e6 * statistics.median(per_step):.1f} us CPU per step "
          f"(min {1e6 * min(per_step):.1f}, max {1e6 * max(per_step):.1f}, {reps} repetitions)")


if __name__ == "__main__":
    main()
