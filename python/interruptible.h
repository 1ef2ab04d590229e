// SPDX-License-Identifier: BSD-3-Clause
// Long library calls from Python: without the GIL, and stopped by Ctrl-C.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace sast::python {

/// Runs `call(stop)` (stop: a std::atomic<bool>& for the library's interrupt parameters) on a
/// worker thread while the calling thread, without the GIL, runs Python's signal handlers every
/// 50 ms (PyErr_CheckSignals: they run on the main thread only, and only a thread holding the
/// GIL can run them). When a handler raises (KeyboardInterrupt for Ctrl-C), `stop` is set, the
/// call is waited for (the library returns promptly once its interrupt flag is set) and the
/// handler's exception is raised; otherwise the call's result is returned, or its exception
/// rethrown. Must be called with the GIL held.
template <class Call>
auto interruptible(Call call) -> decltype(call(std::declval<std::atomic<bool>&>())) {
  using Result = decltype(call(std::declval<std::atomic<bool>&>()));
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  bool signalled = false;
  {
    pybind11::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(call(stop));
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (signalled) continue;
      lock.unlock();
      {
        pybind11::gil_scoped_acquire acquire;
        // The exception a handler raised stays set in this thread's state until thrown below.
        if (PyErr_CheckSignals() != 0) signalled = true;
      }
      if (signalled) stop = true;
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (signalled) throw pybind11::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

/// While it lives, `object` (a planner, which owns its simulator and motion planner and so runs
/// one call at a time) is busy: a second one on it, from another Python thread meanwhile,
/// raises RuntimeError instead of sharing it. Created with the GIL held.
class OneCallAtATime {
 public:
  OneCallAtATime(const void* object, const char* call) : object_(object) {
    if (!busy().insert(object).second)
      throw std::runtime_error(std::string(call) +
                               ": this object is running a call in another thread already");
  }
  ~OneCallAtATime() { busy().erase(object_); }
  OneCallAtATime(const OneCallAtATime&) = delete;
  OneCallAtATime& operator=(const OneCallAtATime&) = delete;

 private:
  // Guarded by the GIL: only ever touched by a thread holding it.
  static std::set<const void*>& busy() {
    static std::set<const void*> objects;
    return objects;
  }
  const void* object_;
};

}  // namespace sast::python
