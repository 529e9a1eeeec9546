// The part of a state machine's inputs that comes from the grasp estimate, filled in one place
// for the task controller and the replay alike (the guards read the low-passed world load).
#pragma once

#include "core/estimation/grasp_estimator.hpp"
#include "core/fsm/fsm_types.hpp"

namespace handover::core::fsm {

inline void copyEstimateInputs(const GraspEstimate& e, FsmInputs& in) {
  in.verticalForce = e.guardLoad.verticalForce;  // f_z^w, low-passed (guardFilterTime)
  in.pullForce = e.guardLoad.pullForce;          // f_pull, low-passed
  in.pullDefined = e.guardLoad.pullDefined;
  in.gripForce = e.gripForce;
  in.minGripForce = e.minGripForce;
  in.contacts = e.contacts;
  in.slipVelocity = e.slipVelocity;
  in.virtualSlipVelocity = e.virtualSlipVelocity;
  in.insideContractedLimitSurface = e.insideVirtualLimitSurface;
}

}  // namespace handover::core::fsm
