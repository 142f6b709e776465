// Links the installed core and checks one known answer (U4's S-curve tip), so the test can fail.
#include <cmath>
#include <cstdio>

#include "cdecom/kinematics/forward.h"

int main() {
  const double pi = std::acos(-1.0);
  cdecom::Arm arm;
  arm.sections = {{1, pi / 2, 0, 0.1}, {-1, pi / 2, 0, 0.1}};
  const cdecom::Vec3 tip = cdecom::forward_kinematics(arm).tip[1].translation();
  std::printf("tip %.12f %.12f %.12f\n", tip.x(), tip.y(), tip.z());
  return (tip - cdecom::Vec3(-2, 0, 2)).norm() < 1e-12 ? 0 : 1;
}
