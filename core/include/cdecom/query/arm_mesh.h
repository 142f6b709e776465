#pragma once
// Whole-arm queries against a triangle-mesh object, flat or round caps (design note §4.4, §4.5,
// §5 "Closed objects"): boolean collision, and separation distance with the closest pair.
//
// Use: prepare an ExactObject once per object, a PreparedArm once per configuration (validates
// and runs the kinematics), then query. The one-call forms do both arm steps per call (collide
// builds only the bounds its traversal reads: none for a section beyond the object's box). Queries
// on a shared const ExactObject are thread-safe (scratch storage is thread_local).
#include <cstddef>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/bvh/arm_bounds.h"
#include "cdecom/bvh/object_bvh.h"
#include "cdecom/bvh/arc_circle.h"
#include "cdecom/distance/point_disc.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

// What the exact method keeps of an object.
struct ExactObject {
  TriangleMesh mesh;
  ObjectBVH bvh;
  bool closed = false;       // watertight and consistently oriented: containment counts (§5)
  double max_abs_coord = 0;  // for the scene scale L of §4.3
  std::size_t bytes() const { return mesh.bytes() + bvh.bytes() + sizeof(*this); }
};

// Builds the tree and checks closedness (analyze_topology). The mesh is taken in world
// coordinates (apply the object pose before).
ExactObject prepare_object(TriangleMesh mesh);

// What the exact method keeps of one arm configuration: sub-arcs and their bounds.
struct PreparedArm {
  // Finer bounds for culling only (§4.5). 12 measured best of 4 to 24 (callgrind, bench_exact: fewer
  // kernel and capsule tests against more spheres to build).
  static constexpr int kPiecesPerArc = 12;
  struct SectionData {
    int first_arc = 0, arc_count = 0;  // into arcs
    double w = 0;
    Eigen::AlignedBox3d backbone_box;  // exact backbone AABB (§4.5), not inflated
    Disc start, end;                   // end discs D(0), D(s)
    ArcCircle circle;                  // the circle the backbone lies on (culling only)
  };
  CapModel caps = CapModel::flat;
  std::vector<SubArc> arcs;
  std::vector<SectionData> sections;
  // The piece spheres of one sub-arc by coordinate: the traversals test them two at a time.
  struct PieceSpheres {
    double x[kPiecesPerArc], y[kPiecesPerArc], z[kPiecesPerArc], r[kPiecesPerArc];
  };
  std::vector<Sphere> arc_spheres;   // one per sub-arc (§4.5), checked before its pieces
  std::vector<PieceSpheres> pieces;  // one per sub-arc: its kPiecesPerArc piece spheres
  std::vector<Capsule> capsules;     // chord capsules of the same pieces (tighter, for triangles):
                                     // sub-arc a owns [a·kPiecesPerArc, (a+1)·kPiecesPerArc)
  Vec3 base_point = Vec3::Zero();    // p_0, used for containment
  double scale = 0;                  // |p_0|_∞ + Σ s_i + max w_i: the arm's part of L (§4.3)
  std::size_t bytes() const;
};

// Validates the arm (InputError, including |κ|w ≥ 1 with flat caps), then fills `out`, reusing
// its storage (only forward_kinematics' two small vectors are allocated per configuration).
void prepare_arm(const Arm& arm, CapModel caps, PreparedArm& out);
PreparedArm prepare_arm(const Arm& arm, CapModel caps);

enum class Traversal {
  bvh,          // object tree + sphere, AABB and capsule pruning (§4.5)
  brute_force,  // every (sub-arc, triangle) pair, no pruning: the reference and the baseline
};

struct QueryOptions {
  Traversal traversal = Traversal::bvh;
  bool containment = true;  // for closed objects, also test p_0 inside (§5); off: surfaces only
};

// Touching counts: a pair collides when its backbone distance is ≤ w + ε, ε = 1e-12·L, with
// L = object max |coordinate| + the arm's scale (§4.3, CONTACT treated as collision).
double contact_tolerance(const PreparedArm& arm, const ExactObject& object);

// True iff the arm solid meets the object (its surface, or for a closed object its interior).
// Stops at the first hit.
bool collide(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options = {});
bool collide(const Arm& arm, CapModel caps, const ExactObject& object, const QueryOptions& options = {});

struct ArmMeshDistance {
  bool collision = false;
  double distance = 0;            // separation, 0 when colliding; +inf for an empty object
  int section = -1;               // section attaining it (0-based)
  int triangle = -1;              // index into object.mesh.triangles; −1 when found by containment
  Vec3 on_arm = Vec3::Zero();     // closest pair; when colliding both are one common point
  Vec3 on_object = Vec3::Zero();
};

// Exact separation between the arm solid and the object (best-first search with the §4.5 lower
// bound). A separation ≤ ε counts as collision and reports 0, consistently with collide().
ArmMeshDistance distance(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options = {});
ArmMeshDistance distance(const Arm& arm, CapModel caps, const ExactObject& object,
                         const QueryOptions& options = {});

}  // namespace cdecom
