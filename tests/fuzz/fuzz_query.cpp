// The exact queries on an arm and a small triangle soup decoded from the input, checked against
// invariants instead of answers (issue 16):
//   collide ⇔ distance reports a collision (separation ≤ ε, then 0);
//   round-cap distance ≤ flat-cap distance (S^F ⊂ S^R, design note §2), so flat ⇒ round;
//   the same verdict after one rigid motion of arm and object (with a 1e-8 m margin: the moved
//   copy is judged with the tube grown by 1e-8 when the original collides, and only when the
//   original is ≥ 2e-8 m away when it does not);
//   BVH and brute force give the same verdict and distance; batch equals the serial loop.
#include <algorithm>
#include <cmath>
#include <vector>

#include "cdecom/query/arm_mesh.h"
#include "cdecom/query/batch.h"
#include "fuzz_common.h"

using namespace cdecom;

namespace {

struct Bytes {
  const std::uint8_t* d;
  std::size_t n, i = 0;
  unsigned u8() { return i < n ? d[i++] : 0; }
  double unit() { return ((u8() << 8) | u8()) / 65535.0; }  // 16-bit quantised, so ties and zeros occur
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
};

Arm decode_arm(Bytes& b) {
  Arm arm;
  const int sections = 1 + static_cast<int>(b.u8() % 3);
  for (int k = 0; k < sections; ++k) {
    Section s;
    s.w = b.range(0.01, 0.1);
    const unsigned mode = b.u8() % 4;  // straight, nearly straight, bent, bent to the flat limit
    const double scale = mode == 0 ? 0 : mode == 1 ? 1e-9 : mode == 2 ? 0.5 : 0.98;
    s.kappa = b.range(-1, 1) * scale / s.w;  // |κ|w ≤ 0.98 < 1: valid with flat caps, room for +1e-8
    s.s = b.range(0.02, 0.6);
    // At most one full turn per section (a few sub-arcs each), so an input takes milliseconds.
    if (std::abs(s.kappa) * s.s > 2 * M_PI) s.s = 2 * M_PI / std::abs(s.kappa);
    s.phi = b.range(-M_PI, M_PI);
    arm.sections.push_back(s);
  }
  return arm;
}

TriangleMesh decode_soup(Bytes& b) {
  TriangleMesh mesh;
  auto point = [&] { return Vec3(b.range(-0.8, 0.8), b.range(-0.8, 0.8), b.range(-0.3, 1.3)); };
  const int triangles = 1 + static_cast<int>(b.u8() % 6);
  for (int t = 0; t < triangles; ++t) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(point());
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  if (b.u8() & 1) {  // a closed tetrahedron, outward oriented, so containment is exercised too
    const int base = static_cast<int>(mesh.vertices.size());
    for (int k = 0; k < 4; ++k) mesh.vertices.push_back(point());
    const Vec3 &p0 = mesh.vertices[base], &p1 = mesh.vertices[base + 1], &p2 = mesh.vertices[base + 2],
               &p3 = mesh.vertices[base + 3];
    const bool flip = (p1 - p0).cross(p2 - p0).dot(p3 - p0) > 0;
    std::array<std::array<int, 3>, 4> f = {{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
    for (auto& t : f) {
      if (flip) std::swap(t[1], t[2]);
      mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
  }
  // The loader's rule (mesh_loader.cpp): zero-area triangles carry no geometry and are dropped.
  std::vector<std::array<int, 3>> kept;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]], c1 = mesh.vertices[t[1]] - a, c2 = mesh.vertices[t[2]] - a;
    const double longest2 = std::max({c1.squaredNorm(), c2.squaredNorm(), (c2 - c1).squaredNorm()});
    if (c1.cross(c2).norm() > 64 * 1.1102230246251565e-16 * longest2) kept.push_back(t);
  }
  mesh.triangles.swap(kept);
  return mesh;
}

Frame decode_motion(Bytes& b) {
  Frame m = Frame::Identity();
  m.linear() = (Eigen::AngleAxisd(b.range(-M_PI, M_PI), Vec3::UnitZ()) *
                Eigen::AngleAxisd(b.range(-M_PI, M_PI), Vec3::UnitY()) *
                Eigen::AngleAxisd(b.range(-M_PI, M_PI), Vec3::UnitX()))
                   .toRotationMatrix();
  m.translation() = Vec3(b.range(-1, 1), b.range(-1, 1), b.range(-1, 1));
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  const Arm arm = decode_arm(b);
  TriangleMesh mesh = decode_soup(b);
  const Frame motion = decode_motion(b);
  if (mesh.triangles.empty()) return 0;
  TriangleMesh moved_mesh = mesh;
  transform(moved_mesh, motion);
  const ExactObject object = prepare_object(mesh), moved_object = prepare_object(moved_mesh);
  Arm moved = arm;
  moved.base = motion * arm.base;

  double flat_distance = 0;
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    const PreparedArm p = prepare_arm(arm, caps);
    const bool hit = collide(p, object);
    const ArmMeshDistance d = distance(p, object);
    if (hit != d.collision) fuzz::broken("collide() and distance() disagree");
    if (d.collision ? d.distance != 0 : !(d.distance > 0)) fuzz::broken("distance is not 0 exactly when colliding");
    if (d.distance > 0 && d.distance <= contact_tolerance(p, object)) fuzz::broken("a separation within ε not a collision");
    if (caps == CapModel::flat) flat_distance = d.distance;
    else if (d.distance > flat_distance + 1e-12) fuzz::broken("round caps farther than flat caps");

    QueryOptions brute;
    brute.traversal = Traversal::brute_force;
    if (collide(p, object, brute) != hit) fuzz::broken("BVH and brute-force collide() disagree");
    const ArmMeshDistance db = distance(p, object, brute);
    if (db.collision != d.collision || std::abs(db.distance - d.distance) > 1e-12)
      fuzz::broken("BVH and brute-force distance() disagree");

    if (hit) {
      Arm grown = moved;
      for (auto& s : grown.sections) s.w += 1e-8;
      if (!collide(grown, caps, moved_object)) fuzz::broken("a rigid motion removed a collision");
    } else if (d.distance >= 2e-8) {
      if (collide(moved, caps, moved_object)) fuzz::broken("a rigid motion created a collision");
      if (std::abs(distance(moved, caps, moved_object).distance - d.distance) > 1e-9)
        fuzz::broken("a rigid motion changed the distance by more than 1e-9 m");
    }

    // Batch against the loop: the original and the moved arm, twice each, on two threads.
    const std::vector<Arm> arms = {arm, moved, arm, moved};
    const auto batch = collide_batch(arms, caps, object, {}, 2);
    const auto dbatch = distance_batch(arms, caps, object, {}, 2);
    const ArmMeshDistance dm = distance(moved, caps, object);
    for (std::size_t k = 0; k < arms.size(); ++k) {
      const ArmMeshDistance& loop = k % 2 ? dm : d;
      if ((batch[k] != 0) != loop.collision) fuzz::broken("collide_batch differs from the loop");
      if (dbatch[k].distance != loop.distance || dbatch[k].collision != loop.collision)
        fuzz::broken("distance_batch differs from the loop");
    }
  }
  return 0;
}
