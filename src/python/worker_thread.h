// worker_thread.h — long work off the Python thread, stoppable: the work runs on a thread of
// its own with the GIL released, while the calling thread, holding the GIL between short waits,
// checks Python's signals (Ctrl-C) and reports progress to a callback — so the callback always
// runs on the thread that called. An exception on the Python side (Ctrl-C, a callback that
// raised) tells the work to stop at its next poll (core/interrupt.h: the renderer between
// tiles, the segmentation at its progress points), joins it and propagates.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "core/interrupt.h"
#include "render/renderer.h"

namespace tl::python {

namespace py = pybind11;

// The render's thread, stopped and joined however the waiting ends: at an exception on the
// Python side (Ctrl-C, a callback that raised) the renderer is told to stop between tiles.
class WorkerThread {
 public:
  template <typename Task>
  explicit WorkerThread(Task task) : thread_(std::move(task)) {}
  ~WorkerThread() {
    if (!thread_.joinable()) return;
    interrupt_flag().store(true);
    {
      py::gil_scoped_release unlocked;
      thread_.join();
    }
    interrupt_flag().store(false);
  }
  void join() {
    py::gil_scoped_release unlocked;
    thread_.join();
  }
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

 private:
  std::thread thread_;
};

// Runs `work` on its own thread while this one, holding the GIL between waits, checks for
// Ctrl-C and reports progress (done, total) to `callback` (None: no reports).
template <typename Work>
auto run_interruptible(Work work, const py::object& callback) {
  std::atomic<int> done{0}, total{0};
  const TileProgress progress = [&](int d, int t) {
    total.store(t, std::memory_order_relaxed);
    done.store(d, std::memory_order_relaxed);
  };
  std::packaged_task<decltype(work(progress))()> task([&] { return work(progress); });
  auto result = task.get_future();
  WorkerThread worker(std::move(task));
  int reported = -1;
  for (bool ready = false; !ready;) {
    {
      py::gil_scoped_release unlocked;
      ready = result.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
    }
    // Ctrl-C (or another signal handler that raised): the worker is stopped by its destructor.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none() && done.load() != reported && total.load() > 0) {
      reported = done.load();
      callback(reported, total.load());
    }
  }
  worker.join();
  return result.get();  // rethrows the worker's exception
}

}  // namespace tl::python
