#pragma once
// NumPy ↔ cdecom conversions shared by the bindings: configurations as float64 arrays of shape
// (3n,) or (m, 3n), [kappa1, s1, phi1, kappa2, ...] (README "Conventions"), radii from the arm.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"

namespace cdecom::python {

namespace py = pybind11;

// A C-contiguous float64 view of `q` (no copy when q already is one). Raises TypeError for a
// non-real dtype (bool, complex, object, strings), InputError naming `what` for a wrong shape.
struct Configurations {
  py::array_t<double, py::array::c_style> array;
  bool batch = false;     // (m, 3n) rather than (3n,)
  std::size_t count = 0;  // m (1 for a single configuration)
  std::size_t sections = 0;
  const double* row(std::size_t k) const { return array.data() + 3 * sections * k; }
};
Configurations configurations(const py::handle& q, std::size_t sections);

// Fills arm.sections (reusing its storage) from one row of 3n values and the radii.
void fill_arm(const double* row, const std::vector<double>& radii, Arm& arm);
std::vector<Arm> arms(const Configurations& q, const std::vector<double>& radii);

// A float64 array of any shape, converted like configurations() (TypeError for non-real dtypes).
py::array_t<double, py::array::c_style> real_array(const py::handle& a, const std::string& what);

CapModel caps_from(const std::string& caps);
std::vector<double> radii_of(const ArmDescription& arm);

}  // namespace cdecom::python
