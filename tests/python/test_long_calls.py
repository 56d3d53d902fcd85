"""Long calls: the progress callback, Ctrl+C (KeyboardInterrupt), and other threads running meanwhile."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import metavol
from conftest import data


def slow_scene():
    return metavol.Scene.load(data("blob-1000.json"))


def test_progress_is_reported_and_ends_at_one():
    shares = []
    metavol.Scene.load(data("sheet-38.json")).volume(rel_error=1e-5, progress=shares.append)
    # The share may step back when error control predicts the next depth's work: it is the meter's, as the
    # command line's progress bar shows it.
    assert len(shares) >= 2 and shares[-1] == 1.0
    assert all(0 <= a <= 1 for a in shares)


def test_ctrl_c_stops_a_long_call_with_keyboard_interrupt():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        slow_scene().volume(rel_error=1e-7)
    assert time.monotonic() - start < 5, "the call did not stop soon after Ctrl+C"


def test_an_exception_in_the_callback_stops_the_call():
    def stop(share):
        raise RuntimeError("enough")

    start = time.monotonic()
    with pytest.raises(RuntimeError, match="enough"):
        slow_scene().volume(rel_error=1e-7, progress=stop)
    assert time.monotonic() - start < 5


def test_ctrl_c_stops_animate():
    s = metavol.Scene.load(data("drops-38.json"))
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        metavol.animate(s, tolerance=1e-6)


def test_the_gil_is_released_while_computing():
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    # One worker thread, so that the ticking thread has a core while the engine computes.
    metavol.Scene.load(data("sheet-38.json")).volume(rel_error=1e-5, threads=1)
    elapsed = time.monotonic() - start
    stop.set()
    t.join()
    assert len(ticks) >= 0.2 * elapsed / 0.01, f"{len(ticks)} ticks in {elapsed:.2f} s"
