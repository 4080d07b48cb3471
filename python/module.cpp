// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module `posturelab`: PostureLab's engine from Python (see python/bindings.hpp).
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "python/bindings.hpp"

namespace posturelab::python {

py::object jsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(py::str(text));
}

std::string pythonToJson(const py::handle& value) {
  // NumPy arrays and scalars (anything with tolist()) become plain lists and numbers.
  const py::cpp_function plain([](const py::object& object) -> py::object {
    if (py::hasattr(object, "tolist")) return object.attr("tolist")();
    throw py::type_error("Object of type " + std::string(py::str(py::type::of(object).attr("__name__"))) +
                         " is not JSON serializable");
  });
  return py::module_::import("json")
      .attr("dumps")(value, py::arg("allow_nan") = false, py::arg("default") = plain)
      .cast<std::string>();
}

ControllerType controllerFromName(const std::string& name) {
  if (const auto type = controllerTypeFromString(name)) return *type;
  throw py::value_error("controller: unknown controller '" + name +
                        "' (feedforward, pd, open-loop, computed-torque)");
}

PlantType plantFromName(const std::string& name) {
  if (const auto type = plantTypeFromString(name)) return *type;
  throw py::value_error("plant: unknown plant '" + name + "' (rigid or box2d)");
}

void runInterruptibly(const std::function<void(const std::atomic<bool>& cancel)>& work, double pollSeconds) {
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::thread worker([&] {
      try {
        work(cancel);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::duration<double>(pollSeconds), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          interrupted = true;
          cancel = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

bool InterruptCheck::poll(long long done, long long total) {
  if (interrupted_) return true;
  py::gil_scoped_acquire gil;
  try {
    if (!progress_.is_none()) progress_(done, total);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  } catch (py::error_already_set& error) {
    error_.emplace(std::move(error));
    interrupted_ = true;
    cancel_ = true;
  }
  return interrupted_;
}

void InterruptCheck::raiseIfInterrupted() {
  if (!interrupted_) return;
  py::error_already_set error = std::move(*error_);
  error_.reset();
  throw error;
}

}  // namespace posturelab::python

PYBIND11_MODULE(_posturelab, module) {
  using namespace posturelab::python;
  module.doc() =
      "The compiled engine of the package posturelab (import posturelab, not this): "
      "curve-constrained hyper-redundant arms, the engine of the workbench and posturelab-cli.";
  module.attr("__version__") = POSTURELAB_VERSION;
  // The classes and functions under the name users import them by (the package posturelab
  // re-exports them): help(), signatures, reprs and pickles say posturelab.Scene.
  const py::object name = module.attr("__name__");
  module.attr("__name__") = "posturelab";
  bindScene(module);
  bindSimulation(module);
  bindKinematics(module);
  bindPlanning(module);
  bindSweep(module);
  module.attr("__name__") = name;
}
