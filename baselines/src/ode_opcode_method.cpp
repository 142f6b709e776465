// ode-opcode:N (see the header).
#include "ode_opcode_method.h"
#include "method_factories.h"

#include <ode/ode.h>

#include <cstdint>
#include <mutex>
#include <stdexcept>

#include "cdecom/error.h"
#include "cdecom/methods/arm_tessellation.h"

static_assert(sizeof(dTriIndex) == sizeof(int), "our int triangle indices are passed to ODE as dTriIndex");
static_assert(sizeof(cdecom::Vec3) == 3 * sizeof(double), "ODE reads Vec3 arrays with a 24-byte stride");

namespace cdecom {

namespace {

// dInitODE2 once per process; trimesh collision also needs ODE's per-thread data in every thread
// that calls dCollide (dInitODE2 allocates it for the initialising thread only).
void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local bool allocated = false;
  if (!allocated) allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
}

}  // namespace

std::string ode_configuration() {
  ensure_ode();
  return dGetConfiguration();
}

struct OdeOpcodeMethod::Body {
  TriangleMesh mesh;
  dTriMeshDataID data = nullptr;
  dGeomID geom = nullptr;

  explicit Body(TriangleMesh m) : mesh(std::move(m)) {
    data = dGeomTriMeshDataCreate();
    // Double data: dReal is double in this build; OPCODE builds its AABB tree here.
    dGeomTriMeshDataBuildDouble(data, mesh.vertices.data(), sizeof(Vec3), static_cast<int>(mesh.vertices.size()),
                                mesh.triangles.data(), static_cast<int>(3 * mesh.triangles.size()), 3 * sizeof(int));
    geom = dCreateTriMesh(nullptr, data, nullptr, nullptr, nullptr);  // no space; identity pose
  }
  ~Body() {
    dGeomDestroy(geom);
    dGeomTriMeshDataDestroy(data);
  }
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  // ODE does not report OPCODE's tree size. ODE builds OPCODE's non-quantized no-leaf tree
  // (OPCODE_Model with mNoLeaf, no mQuantized): T − 1 nodes of one float box (centre and extents,
  // six floats) and two child/primitive words.
  std::size_t bytes() const {
    const std::size_t t = mesh.triangles.size();
    return mesh.bytes() + (t > 0 ? t - 1 : 0) * (6 * sizeof(float) + 2 * sizeof(std::uintptr_t));
  }
};

OdeOpcodeMethod::OdeOpcodeMethod(int n, CapModel caps, HierarchyUpdate update)
    : n_(n), caps_(caps), update_(update), tessellation_(caps, n) {
  ensure_ode();
}

OdeOpcodeMethod::~OdeOpcodeMethod() = default;

std::string OdeOpcodeMethod::name() const {
  return "ode-opcode:" + std::to_string(n_) + (update_ == HierarchyUpdate::refit ? ":refit" : "");
}

void OdeOpcodeMethod::prepare(const TriangleMesh& object) {
  ensure_ode();
  object_ = std::make_unique<Body>(object);
}

void OdeOpcodeMethod::set_configuration(const Arm& arm) {
  ensure_ode();
  if (update_ == HierarchyUpdate::refit && arm_) {
    tessellation_.move(arm, arm_->mesh.vertices, [this] { arm_.reset(); });  // ODE reads these arrays in place
    dGeomTriMeshDataUpdate(arm_->data);
    return;
  }
  arm_.reset();
  arm_ = std::make_unique<Body>(tessellation_.tessellate(arm));
}

bool OdeOpcodeMethod::collide() {
  if (!arm_ || !object_) throw std::logic_error(name() + ": prepare and set_configuration come before collide");
  ensure_ode();  // this thread may not be the one that built the geoms
  dContactGeom contact;
  return dCollide(arm_->geom, object_->geom, 1, &contact, sizeof(dContactGeom)) > 0;
}

std::size_t OdeOpcodeMethod::model_bytes() const { return arm_ ? arm_->bytes() : 0; }

std::size_t OdeOpcodeMethod::object_bytes() const { return object_ ? object_->bytes() : 0; }

std::unique_ptr<Method> make_ode_opcode_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "ode-opcode") return nullptr;
  require_resolution(spec, 24, "triangles", 2000);
  const std::vector<std::string> options = choose_options(spec, {{"rebuild", "refit"}});
  ensure_ode();
  if (!dCheckConfiguration("ODE_EXT_trimesh") || !dCheckConfiguration("ODE_EXT_opcode"))
    throw InputError("--method ode-opcode: this ODE's trimesh collider is not OPCODE (" + std::string(dGetConfiguration()) + ")");
  return std::make_unique<OdeOpcodeMethod>(spec.resolution, caps,
                                           options[0] == "refit" ? HierarchyUpdate::refit : HierarchyUpdate::rebuild);
}

}  // namespace cdecom
