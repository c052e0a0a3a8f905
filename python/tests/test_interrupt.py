# SPDX-License-Identifier: BSD-3-Clause
"""Long calls release the GIL and stop on Ctrl-C."""

import subprocess
import sys
import textwrap
import threading
import time

import mrs


def test_other_python_threads_run_while_a_plan_is_computed():
    start, goal = mrs.generate("polycube", 1000, seed=1), mrs.generate("polycube", 1000, seed=2)
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    t0 = time.perf_counter()
    p = mrs.plan(start, goal)
    elapsed = time.perf_counter() - t0
    done.set()
    counter.join()
    assert p.status == "solved"
    # With the GIL held for the whole call the counter would not advance at all.
    assert ticks > 0.2 * elapsed / 0.001, (ticks, elapsed)


def test_ctrl_c_stops_a_long_call_at_once():
    script = textwrap.dedent("""
        import os, signal, threading, time, mrs
        start, goal = mrs.generate("polycube", 4000, seed=1), mrs.generate("polycube", 4000, seed=2)
        threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.perf_counter()
        try:
            mrs.plan(start, goal)
            print("finished", time.perf_counter() - t0)
        except KeyboardInterrupt:
            print("interrupted", time.perf_counter() - t0, flush=True)
            os._exit(0)
    """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    word, seconds = run.stdout.split()
    # The plan takes seconds; the interrupt comes after 0.5 s and is seen within 20 ms plus scheduling.
    assert word == "interrupted" and float(seconds) < 1.5, run.stdout


def test_ctrl_c_stops_the_computation_too():
    # The deadline handed to the library carries a cancel flag that Ctrl-C raises: after KeyboardInterrupt the
    # worker thread stops within a poll, so the process stops spending CPU (it would spend seconds of it if the
    # abandoned call ran on, as it did before the library took a stop request).
    script = textwrap.dedent("""
        import os, signal, threading, time, mrs
        start, goal = mrs.generate("polycube", 4000, seed=1), mrs.generate("polycube", 4000, seed=2)
        fewer = mrs.generate("polycube", 1000, seed=3)
        for call, after in ((lambda: mrs.plan(start, goal), 0.5),
                            (lambda: mrs.embed(fewer, start, algorithm="exact"), 0.5),
                            # A goal with fewer modules (8 s): past its embedding question, inside plan_fewer.
                            (lambda: mrs.plan(start, fewer), 1.5)):
            threading.Timer(after, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
            try:
                call()
                print("finished")
            except KeyboardInterrupt:
                cpu0 = time.process_time()
                time.sleep(1.0)
                print("interrupted", time.process_time() - cpu0, flush=True)
        os._exit(0)
    """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.split("\n")[:3]
    for line in lines:
        word, cpu = line.split()
        # One idle second: a computation still running on would use about a second of CPU.
        assert word == "interrupted" and float(cpu) < 0.3, run.stdout
