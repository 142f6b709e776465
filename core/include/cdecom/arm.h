#pragma once
// The arm: n constant-curvature sections in the paper's conventions (design note §1).
#include <string>
#include <vector>

#include "cdecom/types.h"

namespace cdecom {

// Section i: signed curvature kappa (1/m), arc length s (m), orientation phi (rad), tube radius w (m).
struct Section {
  double kappa = 0.0;
  double s = 0.0;
  double phi = 0.0;
  double w = 0.0;
};

// flat: the paper's truncated torus with end discs (default); round: swept sphere (design note §2).
enum class CapModel { flat, round };

const char* to_string(CapModel caps);
CapModel cap_model_from_string(const std::string& name);  // throws InputError on an unknown name

// An arm configuration with its base pose G_0 (z_0 tangent to section 1).
struct Arm {
  std::vector<Section> sections;
  Frame base = Frame::Identity();
};

// Throws InputError naming the section and the rule when the arm is not a valid solid:
// at least one section, all values finite, s > 0, w > 0, and |kappa|*w < 1 for flat caps.
void validate_arm(const Arm& arm, CapModel caps);

// validate_arm for every configuration of a batch, before any is used; the message names the
// configuration (1-based): "configuration K: ...".
void validate_arms(const std::vector<Arm>& arms, CapModel caps);

}  // namespace cdecom
