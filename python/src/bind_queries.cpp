// Exact (the core's queries, batch over all cores with the GIL released), Method (every method of
// the one interface, architecture.md "The method interface"), backbone and tessellate.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/methods/method.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/query/arm_mesh.h"
#include "cdecom/query/batch.h"
#include "cdecom/query/self_collision.h"
#include "convert.h"
#include "objects.h"

namespace cdecom::python {

namespace {

// The object and arm of a query class: a Scene brings its arm; a Mesh needs arm=.
struct Target {
  const PyMesh* mesh;
  ArmDescription arm;
};
Target target(const py::object& obj, const py::object& arm, const std::string& who) {
  Target t{nullptr, {}};
  if (py::isinstance<PyScene>(obj)) {
    const PyScene& s = obj.cast<const PyScene&>();
    t.mesh = &s.mesh;
    t.arm = s.arm;
  } else if (py::isinstance<PyMesh>(obj)) {
    t.mesh = &obj.cast<const PyMesh&>();
    if (arm.is_none()) throw InputError(who + ": an object given as a Mesh needs arm=cdecom.Arm(...)");
  } else {
    throw py::type_error(who + ": expected a cdecom.Scene or a cdecom.Mesh");
  }
  if (!arm.is_none()) t.arm = arm.cast<ArmDescription>();
  return t;
}

unsigned thread_count(int threads) {
  if (threads < 0 || threads > 1024) throw InputError("threads: must be 0 (every core) or from 1 to 1024");
  return static_cast<unsigned>(threads);
}

py::array_t<bool> bool_array(const std::vector<std::uint8_t>& v) {
  py::array_t<bool> out(static_cast<py::ssize_t>(v.size()));
  bool* o = out.mutable_data();
  for (std::size_t k = 0; k < v.size(); ++k) o[k] = v[k] != 0;
  return out;
}

// distance() over m configurations, as arrays (one row per configuration).
struct DistanceBatch {
  py::array_t<bool> collision;
  py::array_t<double> distance, on_arm, on_object;
  py::array_t<int> section, triangle;
};

DistanceBatch distance_arrays(const std::vector<ArmMeshDistance>& d) {
  const auto m = static_cast<py::ssize_t>(d.size());
  DistanceBatch b{py::array_t<bool>(m), py::array_t<double>(m), py::array_t<double>({m, py::ssize_t{3}}),
                  py::array_t<double>({m, py::ssize_t{3}}), py::array_t<int>(m), py::array_t<int>(m)};
  bool* c = b.collision.mutable_data();
  double *dist = b.distance.mutable_data(), *pa = b.on_arm.mutable_data(), *po = b.on_object.mutable_data();
  int *sec = b.section.mutable_data(), *tri = b.triangle.mutable_data();
  for (std::size_t k = 0; k < d.size(); ++k) {
    c[k] = d[k].collision;
    dist[k] = d[k].distance;
    sec[k] = d[k].section;
    tri[k] = d[k].triangle;
    for (int j = 0; j < 3; ++j) {
      pa[3 * k + j] = d[k].on_arm[j];
      po[3 * k + j] = d[k].on_object[j];
    }
  }
  return b;
}

class Exact {
 public:
  Exact(const py::object& obj, const py::object& arm, const std::string& caps, bool containment)
      : caps_(caps_from(caps)) {
    Target t = target(obj, arm, "Exact");
    arm_ = t.arm;
    radii_ = radii_of(arm_);
    options_.containment = containment;
    object_ = prepare_object(*t.mesh->mesh);
  }

  py::object collide(const py::handle& q, int threads) {
    const Configurations c = configurations(q, radii_.size());
    const unsigned t = thread_count(threads);
    if (!c.batch) {  // single shot, GIL held: the scratch arm is reused like a planner would
      fill_arm(c.row(0), radii_, scratch_);
      prepare_arm(scratch_, caps_, prepared_);
      return py::bool_(cdecom::collide(prepared_, object_, options_));
    }
    std::vector<std::uint8_t> hits;
    {
      py::gil_scoped_release nogil;
      hits = collide_batch(arms(c, radii_), caps_, object_, options_, t);
    }
    return bool_array(hits);
  }

  py::object distance(const py::handle& q, int threads) {
    const Configurations c = configurations(q, radii_.size());
    const unsigned t = thread_count(threads);
    if (!c.batch) {
      fill_arm(c.row(0), radii_, scratch_);
      prepare_arm(scratch_, caps_, prepared_);
      return py::cast(cdecom::distance(prepared_, object_, options_));
    }
    std::vector<ArmMeshDistance> d;
    {
      py::gil_scoped_release nogil;
      d = distance_batch(arms(c, radii_), caps_, object_, options_, t);
    }
    return py::cast(distance_arrays(d));
  }

  // The certified check of the straight motion q0 → q1 (core/motion/certified_motion.h,
  // motion-and-planning §3): never misses a collision. GIL released while it runs.
  // Self-collision between the arm's sections (core/query/self_collision.h): one configuration
  // gives a SelfDistance, m of them a list, computed over all cores with the GIL released.
  py::object self_distance(const py::handle& q, int threads) {
    const Configurations c = configurations(q, radii_.size());
    if (!c.batch) {
      fill_arm(c.row(0), radii_, scratch_);
      prepare_arm(scratch_, caps_, prepared_);
      return py::cast(cdecom::self_distance(prepared_));
    }
    std::vector<SelfDistance> d;
    {
      py::gil_scoped_release nogil;
      d = self_distance_batch(arms(c, radii_), caps_, thread_count(threads));
    }
    return py::cast(d);
  }

  MotionCheckResult check_motion(const py::handle& q0, const py::handle& q1, bool self_collision) {
    const Configurations a = configurations(q0, radii_.size()), b = configurations(q1, radii_.size());
    if (a.batch || b.batch) throw InputError("check_motion: q0 and q1 must each be one configuration of shape (3n,)");
    Arm from, to;
    fill_arm(a.row(0), radii_, from);
    fill_arm(b.row(0), radii_, to);
    MotionCheckOptions options;
    options.query = options_;
    options.self_collision = self_collision;
    py::gil_scoped_release nogil;
    return cdecom::check_motion(from, to, caps_, object_, options);
  }

  const ArmDescription& arm() const { return arm_; }
  std::string caps() const { return to_string(caps_); }
  bool closed() const { return object_.closed; }
  std::size_t object_bytes() const { return object_.bytes(); }
  std::size_t triangles() const { return object_.mesh.triangles.size(); }

 private:
  CapModel caps_;
  ArmDescription arm_;
  std::vector<double> radii_;
  QueryOptions options_;
  ExactObject object_;
  Arm scratch_;
  PreparedArm prepared_;
};

// One method of the interface. Batch forms run serially (a method instance is stateful) with the
// GIL released; the mutex keeps another Python thread off the instance meanwhile.
class MethodObject {
 public:
  MethodObject(const std::string& spec, const std::string& caps)
      : caps_(caps_from(caps)), method_(make_method(spec, caps_)) {}

  void prepare(const py::object& obj, const py::object& arm) {
    Target t = target(obj, arm, "Method '" + method_->name() + "'");
    std::lock_guard<std::mutex> lock(mutex_);
    prepared_ = false;
    method_->prepare(*t.mesh->mesh);
    method_->prepare_arm(t.arm);
    arm_ = t.arm;
    radii_ = radii_of(arm_);
    prepared_ = true;
  }

  py::object collide(const py::handle& q) {
    return verdicts(q, [this] { return method_->collide(); });
  }

  // Method::self_collide (the rule of README "Self-collision" on the method's own arm model).
  py::object self_collide(const py::handle& q) {
    if (!method_->self_collide())
      throw InputError("Method '" + method_->name() + "' has no self-collision version (those that do: exact, "
                       "fcl-capsules, fcl-octree, fcl-mesh)");
    return verdicts(q, [this] { return *method_->self_collide(); });
  }

  py::object distance(const py::handle& q) {
    const Configurations c = start(q);
    if (!c.batch) {
      std::lock_guard<std::mutex> lock(mutex_);
      fill_arm(c.row(0), radii_, scratch_);
      method_->set_configuration(scratch_);
      const std::optional<double> d = method_->distance();
      return d ? py::object(py::float_(*d)) : py::object(py::none());
    }
    py::array_t<double> out(static_cast<py::ssize_t>(c.count));
    double* o = out.mutable_data();
    each(c, [&](std::size_t k) {
      const std::optional<double> d = method_->distance();
      o[k] = d ? *d : std::numeric_limits<double>::quiet_NaN();
    });
    return std::move(out);
  }

  std::string name() const { return method_->name(); }
  std::string caps() const { return to_string(caps_); }
  bool prepared() const { return prepared_; }
  std::size_t model_bytes() const { return method_->model_bytes(); }
  std::size_t object_bytes() const { return method_->object_bytes(); }

 private:
  // One bool, or a bool array for an (m, 3n) batch (one configuration after another, GIL released).
  template <class Verdict>
  py::object verdicts(const py::handle& q, Verdict verdict) {
    const Configurations c = start(q);
    if (!c.batch) {
      std::lock_guard<std::mutex> lock(mutex_);
      fill_arm(c.row(0), radii_, scratch_);
      method_->set_configuration(scratch_);
      return py::bool_(verdict());
    }
    std::vector<std::uint8_t> hits(c.count);
    each(c, [&](std::size_t k) { hits[k] = verdict(); });
    return bool_array(hits);
  }

  // Sets each configuration of a batch in turn and calls fn(k) after it, with the GIL released.
  template <class Fn>
  void each(const Configurations& c, Fn fn) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    const std::vector<Arm> a = arms(c, radii_);
    validate_arms(a, caps_);
    for (std::size_t k = 0; k < a.size(); ++k) {
      method_->set_configuration(a[k]);
      fn(k);
    }
  }

  Configurations start(const py::handle& q) {
    if (!prepared_) throw InputError("Method '" + method_->name() + "': call prepare(scene_or_mesh) first");
    return configurations(q, radii_.size());
  }
  CapModel caps_;
  std::unique_ptr<Method> method_;
  ArmDescription arm_;
  std::vector<double> radii_;
  bool prepared_ = false;
  Arm scratch_;
  std::mutex mutex_;
};

// The backbone of one configuration: (n, points_per_section, 3), σ from 0 to s_i on each section.
py::array_t<double> backbone(const py::handle& q, int points_per_section) {
  py::array_t<double, py::array::c_style> a = real_array(q, "configurations");
  if (a.ndim() != 1 || a.shape(0) == 0 || a.shape(0) % 3 != 0)
    throw InputError("backbone: expected one configuration of shape (3n,) [kappa1, s1, phi1, ...]");
  if (points_per_section < 2) throw InputError("backbone: points_per_section must be at least 2");
  const std::size_t n = static_cast<std::size_t>(a.shape(0)) / 3;
  Arm arm;
  fill_arm(a.data(), std::vector<double>(n, 1.0), arm);  // w is not used by the backbone
  validate_arm(arm, CapModel::round);                    // finite values, s > 0
  const ArmFrames frames = forward_kinematics(arm);
  py::array_t<double> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(points_per_section), py::ssize_t{3}});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < points_per_section; ++j) {
      const double sigma = arm.sections[i].s * j / (points_per_section - 1);
      const Vec3 p = backbone_point(frames.start[i], arm.sections[i].kappa, sigma);
      for (int d = 0; d < 3; ++d) *o++ = p[d];
    }
  return out;
}

PyMesh tessellate(const py::handle& q, int triangles_per_section, const ArmDescription& arm, const std::string& caps) {
  const std::vector<double> radii = radii_of(arm);
  const Configurations c = configurations(q, radii.size());
  if (c.batch) throw InputError("tessellate: expected one configuration of shape (" + std::to_string(3 * radii.size()) + ",)");
  Arm a;
  fill_arm(c.row(0), radii, a);
  return wrap_mesh(tessellate_arm(a, caps_from(caps), triangles_per_section), "");
}

}  // namespace

void bind_queries(py::module_& m) {
  py::class_<ArmMeshDistance>(m, "Distance", R"doc(
The exact separation of one configuration: distance (m, 0 when colliding), collision, section
(0-based) and triangle (index into the mesh's triangles, -1 when found by containment) attaining
it, and the closest pair on_arm, on_object ((3,) arrays; one common point when colliding).
float(d) is the distance.)doc")
      .def_readonly("collision", &ArmMeshDistance::collision)
      .def_readonly("distance", &ArmMeshDistance::distance)
      .def_readonly("section", &ArmMeshDistance::section)
      .def_readonly("triangle", &ArmMeshDistance::triangle)
      .def_property_readonly("on_arm", [](const ArmMeshDistance& d) { return Vec3(d.on_arm); })
      .def_property_readonly("on_object", [](const ArmMeshDistance& d) { return Vec3(d.on_object); })
      .def("__float__", [](const ArmMeshDistance& d) { return d.distance; })
      .def("__repr__", [](const ArmMeshDistance& d) {
        return "cdecom.Distance(distance=" + std::string(py::repr(py::float_(d.distance))) +
               ", collision=" + (d.collision ? "True" : "False") + ", section=" + std::to_string(d.section) +
               ", triangle=" + std::to_string(d.triangle) + ")";
      });

  py::class_<DistanceBatch>(m, "DistanceBatch", R"doc(
distance() over m configurations: the fields of Distance as arrays, one row per configuration
(collision (m,) bool, distance (m,), section and triangle (m,) int32, on_arm and on_object (m, 3)).)doc")
      .def_readonly("collision", &DistanceBatch::collision)
      .def_readonly("distance", &DistanceBatch::distance)
      .def_readonly("section", &DistanceBatch::section)
      .def_readonly("triangle", &DistanceBatch::triangle)
      .def_readonly("on_arm", &DistanceBatch::on_arm)
      .def_readonly("on_object", &DistanceBatch::on_object)
      .def("__len__", [](const DistanceBatch& b) { return b.distance.shape(0); });

  py::class_<MotionCheckResult>(m, "MotionCheck", R"doc(
The answer of Exact.check_motion(q0, q1): collision (bool); witness_tau, a tau in [0, 1] where the
arm touches the object (-1 when free); clearance_bound, a certified lower bound on the clearance
along the whole motion (0 for a collision); exhausted (the query budget ran out: reported as a
collision, the conservative answer); queries (exact distance queries); seconds; bound (M(q0, q1),
how far any point of the arm moves per unit of tau).)doc")
      .def_readonly("collision", &MotionCheckResult::collision)
      .def_readonly("witness_tau", &MotionCheckResult::witness_tau)
      .def_readonly("clearance_bound", &MotionCheckResult::clearance_bound)
      .def_readonly("exhausted", &MotionCheckResult::exhausted)
      .def_readonly("queries", &MotionCheckResult::queries)
      .def_readonly("seconds", &MotionCheckResult::seconds)
      .def_readonly("bound", &MotionCheckResult::bound)
      .def("__bool__", [](const MotionCheckResult& r) { return r.collision; })
      .def("__repr__", [](const MotionCheckResult& r) {
        return std::string("MotionCheck(collision=") + (r.collision ? "True" : "False") +
               ", witness_tau=" + std::to_string(r.witness_tau) + ", clearance_bound=" +
               std::to_string(r.clearance_bound) + ", queries=" + std::to_string(r.queries) + ")";
      });

  py::class_<SelfDistance>(m, "SelfDistance", R"doc(
Self-collision of one configuration (README "Self-collision"): collision (bool); distance, the least
separation between sections the rule counts (0 when colliding, inf for one section); clearance, the
signed gap of that pair; section_a < section_b (0-based); on_a, on_b the closest pair; exact (False
only with flat caps when the closest pair sits at an end cap: distance is then a lower bound).)doc")
      .def_readonly("collision", &SelfDistance::collision)
      .def_readonly("distance", &SelfDistance::distance)
      .def_readonly("clearance", &SelfDistance::clearance)
      .def_readonly("section_a", &SelfDistance::section_a)
      .def_readonly("section_b", &SelfDistance::section_b)
      .def_property_readonly("on_a", [](const SelfDistance& d) { return Vec3(d.on_a); })
      .def_property_readonly("on_b", [](const SelfDistance& d) { return Vec3(d.on_b); })
      .def_readonly("exact", &SelfDistance::exact)
      .def("__bool__", [](const SelfDistance& d) { return d.collision; })
      .def("__float__", [](const SelfDistance& d) { return d.distance; })
      .def("__repr__", [](const SelfDistance& d) {
        return std::string("SelfDistance(collision=") + (d.collision ? "True" : "False") + ", distance=" +
               std::to_string(d.distance) + ", sections=(" + std::to_string(d.section_a) + ", " +
               std::to_string(d.section_b) + "))";
      });

  py::class_<Exact>(m, "Exact", R"doc(
The exact method: the arm solid (flat or round caps) against a mesh, no tessellation.

Exact(scene_or_mesh, arm=None, caps="flat", containment=True): a Scene brings its arm; a Mesh
needs arm=. For a closed mesh the object is a solid (containment counts) unless containment=False.

collide(q) and distance(q) take one configuration (3n,) or m of them (m, 3n). One configuration
gives a bool / a Distance; m give a bool array / a DistanceBatch, computed over all cores
(threads=0, or that many threads) with the GIL released, identical to the one-by-one loop.)doc")
      .def(py::init<const py::object&, const py::object&, const std::string&, bool>(), py::arg("object"),
           py::arg("arm") = py::none(), py::arg("caps") = "flat", py::arg("containment") = true)
      .def("collide", &Exact::collide, py::arg("q"), py::arg("threads") = 0,
           "True iff the arm solid meets the object (touching counts); bool array for (m, 3n).")
      .def("distance", &Exact::distance, py::arg("q"), py::arg("threads") = 0,
           "Exact separation with the closest pair: Distance, or DistanceBatch for (m, 3n).")
      .def("self_distance", &Exact::self_distance, py::arg("q"), py::arg("threads") = 0,
           "Self-collision between the arm's sections: SelfDistance, or a list of them for (m, 3n).")
      .def("check_motion", &Exact::check_motion, py::arg("q0"), py::arg("q1"), py::arg("self_collision") = false,
           "Certified check of the straight motion q0 -> q1 in (kappa, s, phi) per section (phi not "
           "wrapped): MotionCheck with collision, witness_tau, clearance_bound, queries, seconds; "
           "self_collision=True also counts self-collision between sections.")
      .def_property_readonly("arm", &Exact::arm)
      .def_property_readonly("caps", &Exact::caps)
      .def_property_readonly("closed", &Exact::closed, "The object is a solid (containment counts).")
      .def_property_readonly("object_bytes", &Exact::object_bytes)
      .def_property_readonly("triangles", &Exact::triangles);

  py::class_<MethodObject>(m, "Method", R"doc(
Any method of cdecom's one interface (exact, paper, fcl-mesh:N, bullet-gimpact:N, ode-opcode:N,
cgal-points:N, fcl-capsules:K, fcl-octree:R[:K], with :refit and FCL's bounding volumes), made by make_method.

prepare(scene_or_mesh, arm=None) once per object (returns the method); then collide(q) -> bool
and distance(q) -> float, or None where the method has no distance. For (m, 3n) arrays: a bool
array and a float64 array (NaN where no distance), computed one configuration after another in
this thread with the GIL released (a method instance is stateful; only Exact runs on every core).)doc")
      .def("prepare", [](py::object self, const py::object& obj, const py::object& arm) {
        self.cast<MethodObject&>().prepare(obj, arm);
        return self;
      }, py::arg("object"), py::arg("arm") = py::none())
      .def("collide", &MethodObject::collide, py::arg("q"))
      .def("distance", &MethodObject::distance, py::arg("q"))
      .def("self_collide", &MethodObject::self_collide, py::arg("q"),
           "Self-collision in the method's own model of the arm (exact, fcl-capsules, fcl-octree, fcl-mesh); "
           "a bool, or a bool array for (m, 3n). ValueError for a method without a self version.")
      .def_property_readonly("name", &MethodObject::name)
      .def_property_readonly("caps", &MethodObject::caps)
      .def_property_readonly("prepared", &MethodObject::prepared)
      .def_property_readonly("model_bytes", &MethodObject::model_bytes, "What it stores of the last configuration.")
      .def_property_readonly("object_bytes", &MethodObject::object_bytes, "What it stores of the object.")
      .def("__repr__", [](const MethodObject& mo) { return "cdecom.Method('" + mo.name() + "', caps='" + mo.caps() + "')"; });

  m.def("make_method", [](const std::string& spec, const std::string& caps, const py::object& obj, const py::object& arm) {
    auto method = std::make_unique<MethodObject>(spec, caps);
    if (!obj.is_none()) method->prepare(obj, arm);
    return method;
  }, py::arg("spec"), py::arg("caps") = "flat", py::arg("object") = py::none(), py::arg("arm") = py::none(), R"doc(
Makes a method from its --method name ("exact", "paper", "fcl-mesh:2000", "fcl-mesh:2000:aabb:refit",
...), as cdecom check --method does (same names, same cdecom.InputError messages). With object=
(a Scene, or a Mesh and arm=) it is prepared at once.)doc");

  m.def("backbone", &backbone, py::arg("q"), py::arg("points_per_section") = 32, R"doc(
Backbone points of one configuration (3n,) for plotting: shape (n, points_per_section, 3), from the
start to the tip of each section (base frame at the origin, z up the first tangent).)doc");

  m.def("tessellate", &tessellate, py::arg("q"), py::arg("triangles_per_section"), py::arg("arm"),
        py::arg("caps") = "flat", R"doc(
The arm surface of one configuration as a Mesh (vertices on the exact surface, the tessellation the
mesh baselines use, layout from this configuration's lengths), for plotting.)doc");
}

}  // namespace cdecom::python
