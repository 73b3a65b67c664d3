"""What a long-lived Python process needs: progress, Ctrl-C, the GIL released, no growth."""
import os
import signal
import threading
import time

import numpy as np
import pytest
from conftest import small_scene


def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def test_progress_reaches_every_tile(tl, cache):
    calls = []
    tl.render(small_scene(width=256, height=192), progress=lambda d, t: calls.append((d, t)),
              cache_dir=cache)
    assert calls and calls[-1][0] == calls[-1][1] > 1
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)
    assert threading.current_thread() is threading.main_thread()


def test_ctrl_c_stops_a_render_and_the_next_one_runs(tl, cache):
    scene = small_scene(width=1024, height=1024, spp=256)  # about 30 s to render whole
    tl.render(small_scene(), cache_dir=cache)  # the cells cached: the long part is the render
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        tl.render(scene, cache_dir=cache)
    assert time.monotonic() - start < 5  # stopped between tiles, not at the end
    again = tl.render(small_scene(), cache_dir=cache)
    assert (again.rgba[..., 3] > 0).all()


def test_a_callback_that_raises_stops_the_render(tl, cache):
    def stop(done, total):
        raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        tl.render(small_scene(width=512, height=512, spp=8), progress=stop, cache_dir=cache)
    tl.render(small_scene(), cache_dir=cache)


def test_other_python_threads_run_during_a_render(tl, cache):
    tl.render(small_scene(), cache_dir=cache)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    before = len(ticks)
    tl.render(small_scene(width=512, height=512, spp=16), cache_dir=cache)
    during = len(ticks) - before
    stop.set()
    t.join()
    assert during > 20


def test_no_memory_growth_over_100_renders(tl, cache):
    field = tl.Field.builtin(resolution="33")
    for _ in range(10):
        tl.render(small_scene(), field, cache_dir=cache).rgba.sum()
    start = rss_mb()
    for _ in range(100):
        image = tl.render(small_scene(), field, cache_dir=cache)
        assert np.isfinite(image.rgba).all()
    del image
    assert rss_mb() - start < 15, f"{rss_mb() - start:.1f} MB more after 100 renders"
