# SPDX-License-Identifier: BSD-3-Clause
"""Ctrl-C and the GIL: a long solve runs without the GIL and SIGINT stops it promptly."""
import os
import signal
import threading
import time

import pytest

import sast
from conftest import assert_valid, unreachable_dict

TIME_LIMIT = 300.0  # s: the search would run this long without the interrupt


def test_sigint_stops_a_long_solve_with_keyboard_interrupt():
    problem = sast.Problem.from_dict(unreachable_dict())
    planner = sast.Sast(problem, seed=1, time_limit=TIME_LIMIT)
    ticks = []
    solving = threading.Event()

    def tick():  # Python code that runs only while the solve has released the GIL
        while not solving.is_set():
            time.sleep(0.001)
        while solving.is_set():
            ticks.append(1)
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    solving.set()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            planner.solve()
    finally:
        solving.clear()
        timer.cancel()
        ticker.join()
    elapsed = time.monotonic() - started
    # Ended by the interrupt, not by the time limit (a generous bound, not a timing).
    assert elapsed < TIME_LIMIT / 5
    # The ticker thread ran while solve() was inside the library: the GIL was released.
    assert len(ticks) >= 10


def test_a_planner_solves_again_after_an_interrupt():
    problem = sast.Problem.from_dict(unreachable_dict())
    planner = sast.Sast(problem, seed=1, time_limit=TIME_LIMIT)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        planner.solve()
    timer.join()

    # The module is still usable, and a Python signal handler's own exception stops a solve too.
    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop(signum)

    previous = signal.signal(signal.SIGUSR1, handler)
    try:
        timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGUSR1))
        timer.start()
        with pytest.raises(Stop):
            planner.solve()
        timer.join()
    finally:
        signal.signal(signal.SIGUSR1, previous)


def test_a_handled_signal_does_not_stop_the_solve(swap2):
    # A handler that returns: the solve goes on to its plan.
    received = []
    previous = signal.signal(signal.SIGUSR1, lambda signum, frame: received.append(signum))
    try:
        seen = []

        def progress(p):
            if not seen:
                os.kill(os.getpid(), signal.SIGUSR1)
            seen.append(p)

        result = sast.Sast(swap2, seed=1, time_limit=120).solve(progress=progress)
    finally:
        signal.signal(signal.SIGUSR1, previous)
    assert result.status == sast.SastStatus.Solved, result.reason
    assert received == [signal.SIGUSR1]
    assert_valid(swap2, result.plan)


def test_sigint_stops_a_long_validation(swap2, swap2_solved):
    # The replay at the slowest execution speed takes 20 s or more here (1.5 s at the default
    # 2 rad/s, 4.6 s at 0.5 on this VM); SIGINT stops it in the static checks or in the replay.
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sast.validate(swap2, swap2_solved.plan, execution_speed=0.1)
    timer.join()
    assert time.monotonic() - started < 8.0  # a generous bound, not a timing
    # Without the interrupt the same plan is valid (at the default speed).
    assert sast.validate(swap2, swap2_solved.plan)


def test_a_planner_runs_one_call_at_a_time():
    planner = sast.Sast(sast.Problem.from_dict(unreachable_dict()), seed=1, time_limit=TIME_LIMIT)
    running, stop = threading.Event(), threading.Event()
    outcome = []

    class Stop(Exception):
        pass

    def progress(p):
        running.set()
        if stop.is_set():
            raise Stop()

    def solve():
        try:
            planner.solve(progress=progress)
        except Stop:
            outcome.append("stopped")

    thread = threading.Thread(target=solve)
    thread.start()
    try:
        assert running.wait(60)
        with pytest.raises(RuntimeError, match="another thread"):
            planner.solve()  # instead of sharing the planner's simulator and motion planner
    finally:
        stop.set()
        thread.join(60)
    assert outcome == ["stopped"]
