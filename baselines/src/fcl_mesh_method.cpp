// fcl-mesh:N[:BV][:rebuild|refit] (see fcl_mesh_method.h).
#include "fcl_mesh_method.h"
#include "method_factories.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/error.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/query/self_collision.h"
#include "fcl_bvh.h"

namespace cdecom {

namespace {

constexpr int kMinTriangles = 24;  // tessellation_layout's minimum for a tube

template <typename BV>
class FclMeshMethod final : public Method {
 public:
  FclMeshMethod(int triangles_per_section, CapModel caps, HierarchyUpdate update, std::string bv_name)
      : n_(triangles_per_section), caps_(caps), update_(update), bv_name_(std::move(bv_name)),
        tessellation_(caps, triangles_per_section) {}

  std::string name() const override {
    return "fcl-mesh:" + std::to_string(n_) + (bv_name_ == "obbrss" ? "" : ":" + bv_name_) +
           (update_ == HierarchyUpdate::refit ? ":refit" : "");
  }

  void prepare(const TriangleMesh& object) override { object_ = make_fcl_model<BV>(object); }
  void prepare_arm(const ArmDescription& arm) override {
    tessellation_.set_description(arm);
    triangles_.clear(), spans_.clear(), self_parts_.clear();  // a new layout
  }

  // rebuild: a new tessellation and a new model; refit: the same model's vertices moved and its
  // nodes refit top-down. Both are part of the timed cost.
  void set_configuration(const Arm& arm) override {
    if (update_ == HierarchyUpdate::refit && arm_) {
      tessellation_.move(arm, vertices_, [this] { arm_.reset(); });
      refit_fcl_model_top_down(*arm_, vertices_);
      sections_ = arm.sections;
      return;
    }
    arm_.reset();
    TriangleMesh mesh = tessellation_.tessellate(arm);
    arm_ = make_fcl_model<BV>(mesh);
    vertices_ = std::move(mesh.vertices);  // kept for refit and for the self query, not copied
    if (triangles_.empty()) triangles_ = std::move(mesh.triangles);  // fixed by the layout
    sections_ = arm.sections;
  }

  // Triangle against triangle: surfaces only, so an arm wholly inside a closed object is missed.
  bool collide() override {
    if (!arm_ || !object_) return false;
    const fcl::CollisionRequest<double> request;  // one contact: stop at the first hit
    fcl::CollisionResult<double> result;
    fcl::collide(arm_.get(), kIdentity, object_.get(), kIdentity, request, result);
    return result.isCollision();
  }

  std::optional<double> distance() override {
    if (!arm_ || !object_) return std::numeric_limits<double>::infinity();
    const fcl::DistanceRequest<double> request;
    fcl::DistanceResult<double> result;
    fcl::distance(arm_.get(), kIdentity, object_.get(), kIdentity, request, result);
    // Crossing surfaces give 0 (or FCL's −1 "in collision"): a separation never goes below 0.
    return std::max(0.0, result.min_distance);
  }

  std::optional<bool> self_collide() override { return self_query(true) == 0; }
  std::optional<double> self_distance() override { return self_query(false); }

  std::size_t model_bytes() const override { return fcl_model_bytes(arm_.get()); }
  std::size_t object_bytes() const override { return fcl_model_bytes(object_.get()); }

 private:
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();

  // The self rule (self_counted_parts) on the tessellation: for each section pair and counted part,
  // FCL models of the triangles whose spans meet each part, collided (stop_at_contact: 0 at the
  // first contact) or measured against each other. A triangle straddling the edge of the exempt
  // neighbourhood counts whole. Surfaces only, like the method against objects. The parts slide
  // along the sections with their lengths (and, flat caps, their bends), so the triangles a part
  // picks can change: rebuild makes its models per query; refit keeps a model while its triangles
  // stay the same and refits it top-down, building only when they change.
  double self_query(bool stop_at_contact) {
    double best = std::numeric_limits<double>::infinity();
    if (!arm_) return best;
    if (spans_.empty()) spans_ = tessellation_spans(tessellation_.layout());
    ++self_round_;
    auto model = [&](int section, SelfCountedParts::Range r) -> FclModel<BV>* {
      const double lo = r.lo / sections_[section].s, hi = r.hi / sections_[section].s;
      std::vector<std::array<int, 3>> subset;
      for (std::size_t t = 0; t < triangles_.size(); ++t) {
        const TriangleSpan& sp = spans_[t];
        const bool meets = sp.lo == sp.hi ? lo <= sp.lo && sp.lo <= hi : sp.lo < hi && sp.hi > lo;
        if (sp.section == section && meets) subset.push_back(triangles_[t]);
      }
      const std::vector<fcl::Triangle> picked = fcl_triangles(subset);
      for (SelfPart& p : self_parts_) {
        if (p.triangles.size() != picked.size() ||
            !std::equal(picked.begin(), picked.end(), p.triangles.begin(), [](const fcl::Triangle& x, const fcl::Triangle& y) {
              return x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
            }))
          continue;
        if (p.round != self_round_) {  // built for an earlier configuration
          if (update_ == HierarchyUpdate::refit && p.model) refit_fcl_model_top_down(*p.model, vertices_);
          else p.model = make_fcl_model<BV>(vertices_, picked);
          p.round = self_round_;
        }
        return p.model.get();
      }
      self_parts_.push_back({picked, make_fcl_model<BV>(vertices_, picked), self_round_});
      return self_parts_.back().model.get();
    };
    const int ns = static_cast<int>(sections_.size());
    for (int i = 0; i < ns; ++i)
      for (int j = i + 1; j < ns; ++j) {
        const SelfCountedParts parts = self_counted_parts(sections_[i], sections_[j], j == i + 1, caps_);
        for (int p = 0; p < parts.n; ++p) {
          FclModel<BV>* a = model(i, parts.a[p]);
          FclModel<BV>* b = model(j, parts.b[p]);
          if (!a || !b) continue;
          if (stop_at_contact) {
            const fcl::CollisionRequest<double> request;
            fcl::CollisionResult<double> result;
            fcl::collide(a, kIdentity, b, kIdentity, request, result);
            if (result.isCollision()) return 0;
          } else {
            const fcl::DistanceRequest<double> request;
            fcl::DistanceResult<double> result;
            fcl::distance(a, kIdentity, b, kIdentity, request, result);
            best = std::min(best, std::max(0.0, result.min_distance));
          }
        }
      }
    // Parts this configuration did not use are dropped, so the cache holds one arm's worth.
    self_parts_.erase(std::remove_if(self_parts_.begin(), self_parts_.end(),
                                     [&](const SelfPart& p) { return p.round != self_round_; }),
                      self_parts_.end());
    return best;
  }

  struct SelfPart {
    std::vector<fcl::Triangle> triangles;
    std::shared_ptr<FclModel<BV>> model;
    std::uint64_t round = 0;  // the self query that last built or refit it
  };
  std::vector<SelfPart> self_parts_;
  std::uint64_t self_round_ = 0;

  int n_;
  CapModel caps_;
  HierarchyUpdate update_;
  std::string bv_name_;
  TessellatedArm tessellation_;
  std::vector<Vec3> vertices_;  // the arm's vertices (refit: moved in place)
  std::vector<std::array<int, 3>> triangles_;  // the layout's triangles and where they lie
  std::vector<TriangleSpan> spans_;
  std::vector<Section> sections_;  // of the configuration, for the self rule
  std::shared_ptr<FclModel<BV>> object_, arm_;  // both in world coordinates
};

template <typename BV>
std::unique_ptr<Method> make(int n, CapModel caps, HierarchyUpdate update, const std::string& bv) {
  return std::make_unique<FclMeshMethod<BV>>(n, caps, update, bv);
}

}  // namespace

std::unique_ptr<Method> make_fcl_mesh_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "fcl-mesh") return nullptr;
  require_resolution(spec, kMinTriangles, "triangles", 2000);
  const std::vector<std::string> o = choose_options(spec, {{"obbrss", "aabb", "rss", "kios"}, {"rebuild", "refit"}});
  const HierarchyUpdate update = o[1] == "refit" ? HierarchyUpdate::refit : HierarchyUpdate::rebuild;
  const int n = spec.resolution;
  if (o[0] == "aabb") return make<fcl::AABB<double>>(n, caps, update, o[0]);
  if (o[0] == "rss") return make<fcl::RSS<double>>(n, caps, update, o[0]);
  if (o[0] == "kios") return make<fcl::kIOS<double>>(n, caps, update, o[0]);
  return make<fcl::OBBRSS<double>>(n, caps, update, o[0]);
}

}  // namespace cdecom
