#include "polyform/physics/wheel_hinge.hpp"

namespace polyform {

void WheelHinge::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = 5;
  info->nub = 1;
}

}  // namespace polyform
