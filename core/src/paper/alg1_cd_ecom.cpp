// Algorithm 1, CD-ECoM: dispatch per (face, section) pair and the public entry points.
#include <cmath>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "paper_internal.h"

namespace cdecom::paper {

const char* to_string(PaperStep step) {
  switch (step) {
    case PaperStep::ss_plane_far: return "Alg 2: d(seg, Q) > w";
    case PaperStep::ss_edges_far: return "Alg 2: d_min(seg, e_k) > w";
    case PaperStep::ss_interior: return "Alg 2: p interior";
    case PaperStep::ss_cap_in_slab: return "Alg 2: p endpoint, q within slab";
    case PaperStep::ss_cap_outside: return "Alg 2: p endpoint, q outside slab";
    case PaperStep::cs_case1: return "Alg 3 Case 1";
    case PaperStep::cs_case2: return "Alg 3 Case 2";
    case PaperStep::cs_case3: return "Alg 3 Case 3";
    case PaperStep::cs_case4: return "Alg 3 Case 4";
    case PaperStep::cs_case5: return "Alg 3 Case 5";
    case PaperStep::ncs_proc1_far: return "Alg 4: Procedure 1 > w";
    case PaperStep::ncs_proc2_far: return "Alg 4: Procedure 2 > w";
    case PaperStep::ncs_proc3_far: return "Alg 4: Procedure 3 > w";
    case PaperStep::ncs_interior: return "Alg 4: p interior";
    case PaperStep::ncs_cap_in_slab: return "Alg 4: p endpoint, q within slab";
    case PaperStep::ncs_cap_outside: return "Alg 4: p endpoint, q outside slab";
  }
  return "?";
}

namespace detail {

namespace {

PaperStep cs_step(int cs_case) {
  switch (cs_case) {
    case 1: return PaperStep::cs_case1;
    case 2: return PaperStep::cs_case2;
    case 3: return PaperStep::cs_case3;
    case 4: return PaperStep::cs_case4;
    default: return PaperStep::cs_case5;
  }
}

// "P_i intersects f_j at line segment l_j^i": the cut of the convex face by the plane through
// p_{i-1} with normal y_i. Returns 0 (no cut), 1 (segment [v1, v2], possibly a point) or
// 2 (f_j lies in P_i).
int plane_cut(const CurvedSection& cs, const Face& face, Vec3* v1, Vec3* v2) {
  const std::size_t n = face.v.size();
  std::vector<double> sd(n);
  bool all_zero = true;
  for (std::size_t k = 0; k < n; ++k) {
    sd[k] = checked((face.v[k] - cs.o).dot(cs.y), "Alg 1 cut of f_j by P_i");
    all_zero = all_zero && sd[k] == 0.0;
  }
  if (all_zero) return 2;
  std::vector<Vec3> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = (k + 1) % n;
    if (sd[k] == 0.0) pts.push_back(face.v[k]);
    if ((sd[k] < 0 && sd[m] > 0) || (sd[k] > 0 && sd[m] < 0))
      pts.push_back(face.v[k] + (sd[k] / (sd[k] - sd[m])) * (face.v[m] - face.v[k]));
  }
  if (pts.empty()) return 0;
  *v1 = pts[0];
  *v2 = pts[0];
  for (const Vec3& p : pts)
    if ((p - *v1).squaredNorm() > (*v2 - *v1).squaredNorm()) *v2 = p;  // footnote 2: v1 = v2 allowed
  return 1;
}

void validate_section(const Section& sec) {
  if (!std::isfinite(sec.kappa) || !std::isfinite(sec.s) || !std::isfinite(sec.phi) ||
      !std::isfinite(sec.w) || !(sec.s > 0) || !(sec.w > 0))
    throw InputError("paper CD-ECoM port: section needs finite values, s > 0 and w > 0");
}

}  // namespace

PaperTrace section_face(const Frame& F, const Section& sec, const Face& face) {
  PaperTrace tr;
  // Alg 1: "if kappa_i == 0" taken literally; any kappa != 0, however tiny, goes through the
  // centre-based CS/NCS path with c_i about 1/|kappa| away (#9).
  if (sec.kappa == 0.0) {
    ss_collision_check(F, sec, face, &tr);
    return tr;
  }
  const CurvedSection cs(F, sec);
  Vec3 v1, v2;
  const int cut = plane_cut(cs, face, &v1, &v2);
  if (cut == 1) {
    tr.plane_cuts_face = true;
    const CsResult r = cs_collision_check(cs, v1, v2);
    tr.cs_case = r.cs_case;
    if (r.collide) {
      tr.collide = true;
      tr.step = cs_step(r.cs_case);
      return tr;
    }
  } else if (cut == 2) {
    // f_j lies in P_i: the cut is the whole face, not a segment. Reading (more collisions): Alg 3
    // on every edge of f_j as an l_j^i.
    tr.plane_cuts_face = true;
    for (std::size_t k = 0; k < face.v.size(); ++k) {
      const CsResult r = cs_collision_check(cs, face.v[k], face.v[(k + 1) % face.v.size()]);
      if (r.collide) {
        tr.cs_case = r.cs_case;
        tr.collide = true;
        tr.step = cs_step(r.cs_case);
        return tr;
      }
    }
  }
  // Alg 1: "if Collision == False then NCS-CollisionCheck", whether or not P_i cut f_j.
  ncs_collision_check(cs, face, &tr);
  return tr;
}

}  // namespace detail

PaperTrace paper_section_face_check(const Frame& F, const Section& section,
                                    const std::vector<Vec3>& face) {
  detail::validate_section(section);
  if (!F.matrix().allFinite()) throw InputError("paper CD-ECoM port: section frame must be finite");
  return detail::section_face(F, section, detail::make_face(face));
}

bool paper_section_face_collide(const Frame& F, const Section& section,
                                const std::vector<Vec3>& face) {
  return paper_section_face_check(F, section, face).collide;
}

bool paper_collide(const Arm& arm, const TriangleMesh& mesh) {
  // Finite values, s > 0, w > 0; |kappa| w < 1 is deliberately not required (flaw #8 is measured).
  validate_arm(arm, CapModel::round);
  const ArmFrames frames = forward_kinematics(arm);
  std::vector<Vec3> tri(3);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int idx = t[static_cast<std::size_t>(k)];
      if (idx < 0 || static_cast<std::size_t>(idx) >= mesh.vertices.size())
        throw InputError("paper CD-ECoM port: triangle index out of range");
      tri[static_cast<std::size_t>(k)] = mesh.vertices[static_cast<std::size_t>(idx)];
    }
    const detail::Face face = detail::make_face(tri);
    // Alg 1: "for each face f_j and each arm section i"; the first hit returns.
    for (std::size_t i = 0; i < arm.sections.size(); ++i)
      if (detail::section_face(frames.start[i], arm.sections[i], face).collide) return true;
  }
  return false;
}

}  // namespace cdecom::paper
