// The compiled part of the `cdecom` Python package (python/README.md).
#include <pybind11/pybind11.h>

#include "cdecom/error.h"
#include "objects.h"

namespace py = pybind11;

PYBIND11_MODULE(_cdecom, m) {
  m.doc() = "cdecom's exact core, io and every method of its one interface (see the package docstring).";
  // Bad input raises cdecom.InputError (a ValueError) with the CLI's one-line message.
  auto& input_error = py::register_exception<cdecom::InputError>(m, "InputError", PyExc_ValueError);
  input_error.attr("__doc__") =
      "Bad input (a file, a configuration, a method name): one line naming where and the rule broken, "
      "the message cdecom's program prints before exiting with status 2.";
  cdecom::python::bind_objects(m);
  cdecom::python::bind_queries(m);
}
