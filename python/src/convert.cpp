#include "convert.h"

#include <sstream>

#include "cdecom/error.h"

namespace cdecom::python {

namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s << (d ? ", " : "") << a.shape(d);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

}  // namespace

py::array_t<double, py::array::c_style> real_array(const py::handle& obj, const std::string& what) {
  // Fast path: already a C-contiguous float64 array, used as it is.
  if (py::isinstance<py::array_t<double, py::array::c_style>>(obj))
    return py::reinterpret_borrow<py::array_t<double, py::array::c_style>>(obj);
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(what + ": expected an array of real numbers (float64)");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(what + ": dtype " + std::string(py::str(a.dtype())) +
                         " is not a real number type (float64 expected)");
  auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!converted) throw py::type_error(what + ": cannot be converted to float64");
  return py::reinterpret_borrow<py::array_t<double, py::array::c_style>>(converted);
}

Configurations configurations(const py::handle& q, std::size_t sections) {
  Configurations c{real_array(q, "configurations")};
  c.sections = sections;
  const py::ssize_t dof = static_cast<py::ssize_t>(3 * sections);
  const py::ssize_t nd = c.array.ndim();
  if ((nd != 1 && nd != 2) || c.array.shape(nd - 1) != dof) {
    std::ostringstream m;
    m << "configurations: expected shape (" << dof << ",) or (m, " << dof << ") for an arm of " << sections
      << " sections [kappa1, s1, phi1, ...], got shape " << shape_text(c.array);
    throw InputError(m.str());
  }
  c.batch = nd == 2;
  c.count = c.batch ? static_cast<std::size_t>(c.array.shape(0)) : 1;
  return c;
}

void fill_arm(const double* row, const std::vector<double>& radii, Arm& arm) {
  arm.sections.resize(radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i)
    arm.sections[i] = Section{row[3 * i], row[3 * i + 1], row[3 * i + 2], radii[i]};
}

std::vector<Arm> arms(const Configurations& q, const std::vector<double>& radii) {
  std::vector<Arm> out(q.count);
  for (std::size_t k = 0; k < q.count; ++k) fill_arm(q.row(k), radii, out[k]);
  return out;
}

CapModel caps_from(const std::string& caps) { return cap_model_from_string(caps); }

std::vector<double> radii_of(const ArmDescription& arm) {
  std::vector<double> r;
  for (const SectionShape& s : arm.sections) r.push_back(s.radius);
  return r;
}

}  // namespace cdecom::python
