#include "paper_method.h"

#include "cdecom/paper/cd_ecom_2012.h"

namespace cdecom {

void PaperMethod::set_configuration(const Arm& arm) {
  // The paper has no precondition on |κ|w (flaw #8 is measured, not prevented), so only the
  // basic validity rules apply here.
  validate_arm(arm, CapModel::round);
  arm_ = arm;
}

bool PaperMethod::collide() { return paper::paper_collide(arm_, object_); }

}  // namespace cdecom
