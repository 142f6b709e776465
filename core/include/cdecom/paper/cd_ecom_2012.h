#pragma once
// A literal port of CD-ECoM (ICRA 2012): Algorithm 1 (CD-ECoM), Algorithm 2 (SS-CollisionCheck),
// Algorithm 3 (CS-CollisionCheck), Algorithm 4 (NCS-CollisionCheck) and Procedures 1-3.
//
// This is a baseline for reproducing the paper and measuring its flaws (design note §3, #1-#12),
// NOT a correct collision test: it is deliberately not fixed. Where the text is ambiguous the port
// takes the reading that reports MORE collisions; each reading is documented at the step it
// affects (core/src/paper/). Nothing here depends on the exact kernel under cdecom/distance.
//
// Conventions: the section frame F_i of forward_kinematics (origin p_{i-1}, z_i tangent, arc in the
// (x_i, z_i) plane P_i), centre c_i = o_i - x_i/kappa_i, radius r_i = 1/|kappa_i|, polar system
// (rho, theta) about c_i with x_i as polar axis and theta in [0, 2*pi) (eq. (1), (2)).
#include <optional>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/mesh/triangle_mesh.h"
#include "cdecom/types.h"

namespace cdecom::paper {

// The step of the paper that produced the answer for one (section, face) pair.
enum class PaperStep {
  ss_plane_far,     // Alg 2: d(seg, Q_j) > w
  ss_edges_far,     // Alg 2: d_min(seg, e_k) > w
  ss_interior,      // Alg 2: p is not an endpoint -> collision
  ss_cap_in_slab,   // Alg 2: p is an endpoint and q is "on H" (read: within the slab) -> collision
  ss_cap_outside,   // Alg 2: p is an endpoint and q is not on H -> free
  cs_case1,         // Alg 3 Case 1 -> free (NCS then runs)
  cs_case2,         // Alg 3 Case 2 -> collision
  cs_case3,         // Alg 3 Case 3 -> collision if q in cs_i
  cs_case4,         // Alg 3 Case 4 -> collision
  cs_case5,         // Alg 3 Case 5 -> collision
  ncs_proc1_far,    // Alg 4: Procedure 1 distance > w
  ncs_proc2_far,    // Alg 4: Procedure 2 distance > w
  ncs_proc3_far,    // Alg 4: Procedure 3 distance > w
  ncs_interior,     // Alg 4: p is not an endpoint -> collision
  ncs_cap_in_slab,  // Alg 4: p is an endpoint and q within the slab -> collision
  ncs_cap_outside,  // Alg 4: p is an endpoint and q outside the slab -> free
};

const char* to_string(PaperStep step);

// What the port computed for one (section, face) pair. The distances are the values the paper's
// steps returned (not true distances); unset when the step did not run.
struct PaperTrace {
  bool collide = false;
  PaperStep step = PaperStep::ncs_proc1_far;
  bool plane_cuts_face = false;   // Alg 1: P_i intersects f_j (so Alg 3 ran)
  int cs_case = 0;                // Alg 3: 1-5 for the case that answered, 0 if none did
  std::optional<double> d_plane;  // Alg 2: d(seg_i, Q_j)
  std::optional<double> d_edges;  // Alg 2: min_k d_min(seg_i, e_k)
  std::optional<double> d_proc1;  // Procedure 1: d_min(cir_i, Q_j)
  std::optional<double> d_proc2;  // Procedure 2: d_min(p_{i/i-1}, f_j)
  std::optional<double> d_proc3;  // Procedure 3: min_k d_min(seg_i, e_k)
};

// One section (start frame F from forward_kinematics) against one convex planar polygon face,
// vertices in order (the paper's f_j; a triangle here). Algorithm 1's body for this pair:
// SS if kappa == 0 exactly, else CS (when P_i cuts f_j) then NCS. Throws InputError for invalid
// sections (non-finite, s <= 0, w <= 0; |kappa| w >= 1 is allowed, see #8), for a face with fewer
// than 3 vertices or non-finite coordinates, and when a step of the paper overflows (|kappa| so
// small that c_i is not representable): the port never returns a NaN-based answer silently.
PaperTrace paper_section_face_check(const Frame& F, const Section& section,
                                    const std::vector<Vec3>& face);
bool paper_section_face_collide(const Frame& F, const Section& section,
                                const std::vector<Vec3>& face);

// Algorithm 1: the whole arm against all faces of the mesh (faces outer, sections inner, as the
// paper's loop reads); returns at the first hit. No containment test (flaw #11).
bool paper_collide(const Arm& arm, const TriangleMesh& mesh);

}  // namespace cdecom::paper
