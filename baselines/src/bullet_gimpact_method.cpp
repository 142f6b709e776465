// bullet-gimpact:N (see the header). Bullet is the double-precision build (bullet-float64.pc
// defines BT_USE_DOUBLE_PRECISION), so btScalar is double and our vertex arrays are used in place.
#include "bullet_gimpact_method.h"
#include "method_factories.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <stdexcept>
#include <type_traits>

#include "cdecom/methods/arm_tessellation.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "bullet-gimpact needs Bullet's double-precision build (pkg-config bullet-float64)"
#endif
static_assert(std::is_same<btScalar, double>::value, "btScalar must be double");
static_assert(sizeof(cdecom::Vec3) == 3 * sizeof(double), "Bullet reads Vec3 arrays with a 24-byte stride");

namespace cdecom {

// Dispatcher and world for contactPairTest; the objects are never added to it (no broadphase).
struct BulletGImpactMethod::World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  btGImpactCollisionAlgorithm::CreateFunc closest_points_cf;

  World() {
    btGImpactCollisionAlgorithm::registerAlgorithm(&dispatcher);
    // registerAlgorithm fills only the contact-point table, but contactPairTest looks in the
    // closest-points table: without this GImpact pairs get no algorithm and report no contacts.
    dispatcher.registerClosestPointsCreateFunc(GIMPACT_SHAPE_PROXYTYPE, GIMPACT_SHAPE_PROXYTYPE, &closest_points_cf);
  }
};

struct BulletGImpactMethod::Body {
  TriangleMesh mesh;
  std::unique_ptr<btTriangleIndexVertexArray> arrays;
  std::unique_ptr<btGImpactMeshShape> shape;
  btCollisionObject object;
  Eigen::AlignedBox3d built_box;  // the vertices' box when the tree was built

  explicit Body(TriangleMesh m) : mesh(std::move(m)) {
    btIndexedMesh im;
    im.m_numTriangles = static_cast<int>(mesh.triangles.size());
    im.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(mesh.triangles.data());
    im.m_triangleIndexStride = 3 * sizeof(int);
    im.m_numVertices = static_cast<int>(mesh.vertices.size());
    im.m_vertexBase = reinterpret_cast<const unsigned char*>(mesh.vertices.data());
    im.m_vertexStride = sizeof(Vec3);
    im.m_indexType = PHY_INTEGER;
    im.m_vertexType = PHY_DOUBLE;
    arrays = std::make_unique<btTriangleIndexVertexArray>();
    arrays->addIndexedMesh(im, PHY_INTEGER);
    shape = std::make_unique<btGImpactMeshShape>(arrays.get());
    // Margin 0 so the shapes are the meshes themselves; updateBound builds the box trees.
    shape->setMargin(0);
    shape->updateBound();
    object.setCollisionShape(shape.get());
    built_box = bounding_box(mesh);
  }

  // After the vertices moved in place: refits the tree and returns true, or returns false (tree
  // untouched) when the mesh left the quantization box, which GImpact's build makes 1 unit larger
  // than built_box on every side (btGImpactQuantizedBvh::calc_quantization's default margin);
  // a small allowance stays for rounding.
  bool refit() {
    Eigen::AlignedBox3d limit = built_box;
    limit.min().array() -= kQuantizationMargin;
    limit.max().array() += kQuantizationMargin;
    if (!limit.contains(bounding_box(mesh))) return false;
    shape->postUpdate();
    shape->updateBound();
    return true;
  }
  static constexpr double kQuantizationMargin = 1.0 - 1e-6;

  std::size_t bytes() const {
    std::size_t b = mesh.bytes();
    for (int i = 0; i < shape->getMeshPartCount(); ++i)
      b += static_cast<std::size_t>(shape->getMeshPart(i)->getBoxSet()->getNodeCount()) * sizeof(BT_QUANTIZED_BVH_NODE);
    return b;
  }
};

namespace {

// Stops caring after the first point at or inside contact (Bullet still finishes the pair).
struct FirstContact : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() <= 0) hit = true;
    return 0;
  }
};

}  // namespace

BulletGImpactMethod::BulletGImpactMethod(int n, CapModel caps, HierarchyUpdate update)
    : n_(n), caps_(caps), update_(update), tessellation_(caps, n), world_(std::make_unique<World>()) {}

BulletGImpactMethod::~BulletGImpactMethod() = default;

std::string BulletGImpactMethod::name() const {
  return "bullet-gimpact:" + std::to_string(n_) + (update_ == HierarchyUpdate::refit ? ":refit" : "");
}

void BulletGImpactMethod::prepare(const TriangleMesh& object) { object_ = std::make_unique<Body>(object); }

void BulletGImpactMethod::set_configuration(const Arm& arm) {
  if (update_ == HierarchyUpdate::refit && arm_) {
    tessellation_.move(arm, arm_->mesh.vertices, [this] { arm_.reset(); });  // Bullet reads these arrays in place
    if (arm_->refit()) return;
    ++refit_fallbacks_;
  }
  arm_.reset();  // before the new build, so peak memory is one arm
  arm_ = std::make_unique<Body>(tessellation_.tessellate(arm));
}

bool BulletGImpactMethod::collide() {
  if (!arm_ || !object_) throw std::logic_error(name() + ": prepare and set_configuration come before collide");
  FirstContact result;
  result.m_closestDistanceThreshold = 0;
  world_->world.contactPairTest(&arm_->object, &object_->object, result);
  return result.hit;
}

std::size_t BulletGImpactMethod::model_bytes() const { return arm_ ? arm_->bytes() : 0; }

std::size_t BulletGImpactMethod::object_bytes() const { return object_ ? object_->bytes() : 0; }

const btGImpactMeshShape* BulletGImpactMethod::arm_shape() const { return arm_ ? arm_->shape.get() : nullptr; }

const btGImpactMeshShape* BulletGImpactMethod::object_shape() const {
  return object_ ? object_->shape.get() : nullptr;
}

std::unique_ptr<Method> make_bullet_gimpact_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "bullet-gimpact") return nullptr;
  require_resolution(spec, 24, "triangles", 2000);
  const std::vector<std::string> options = choose_options(spec, {{"rebuild", "refit"}});
  return std::make_unique<BulletGImpactMethod>(spec.resolution, caps,
                                               options[0] == "refit" ? HierarchyUpdate::refit : HierarchyUpdate::rebuild);
}

}  // namespace cdecom
