// The column table of the telemetry record.
#include "app/runtime/telemetry.hpp"

#include <limits>
#include <type_traits>

namespace handover::app {
namespace {

using Record = TelemetryRecord;
using Robot = RobotTelemetry;

// Stores a recorded value into a field of any arithmetic type (flags: non-zero is true). An
// integer value outside the field's range (or not finite) stores 0, so a reader that reads the
// field back sees the mismatch.
template <typename Field>
void assignField(Field& field, double value) {
  if constexpr (std::is_same_v<Field, bool>) {
    field = value != 0.0;
  } else if constexpr (std::is_integral_v<Field>) {
    const bool fits = value >= static_cast<double>(std::numeric_limits<Field>::min()) &&
                      value < static_cast<double>(std::numeric_limits<Field>::max()) + 1.0;
    field = fits ? static_cast<Field>(value) : Field{0};
  } else {
    field = value;
  }
}

#define HANDOVER_RECORD_COLUMN(name, unit, expression)                         \
  TelemetryColumn {                                                            \
    name, unit, [](const Record& r, int) -> double { return expression; }, -1, \
        [](Record& r, int, double value) { assignField(expression, value); }   \
  }
#define HANDOVER_ROBOT_COLUMN(name, unit, expression)    \
  TelemetryColumn {                                      \
    name, unit,                                          \
        [](const Record& record, int index) -> double {  \
          const Robot& r = record.robots[index];         \
          return expression;                             \
        },                                               \
        0, [](Record& record, int index, double value) { \
          Robot& r = record.robots[index];               \
          assignField(expression, value);                \
        }                                                \
  }

}  // namespace

std::vector<TelemetryColumn> telemetryColumns(int robotCount) {
  std::vector<TelemetryColumn> columns{
      HANDOVER_RECORD_COLUMN("tick", "1", r.tick),
      HANDOVER_RECORD_COLUMN("time", "s", r.time),
      HANDOVER_RECORD_COLUMN("parameter_version", "1", r.parameterVersion),
      HANDOVER_RECORD_COLUMN("loop_period", "s", r.period),
      HANDOVER_RECORD_COLUMN("loop_execution", "s", r.execution),
      HANDOVER_RECORD_COLUMN("loop_overrun", "1", r.overrun),
      HANDOVER_RECORD_COLUMN("object_x", "m", r.objectPosition[0]),
      HANDOVER_RECORD_COLUMN("object_y", "m", r.objectPosition[1]),
      HANDOVER_RECORD_COLUMN("object_angle", "rad", r.objectAngle),
      HANDOVER_RECORD_COLUMN("object_dropped", "1", r.dropped),
      HANDOVER_RECORD_COLUMN("giver_hand_force", "N", r.giverHandForce),
      HANDOVER_RECORD_COLUMN("receiver_hand_force", "N", r.receiverHandForce),
      HANDOVER_RECORD_COLUMN("giver_hand_support", "N", r.giverHandSupport),
      HANDOVER_RECORD_COLUMN("receiver_hand_support", "N", r.receiverHandSupport),
      HANDOVER_RECORD_COLUMN("giver_phase", "1", r.giverPhase),
      HANDOVER_RECORD_COLUMN("receiver_phase", "1", r.receiverPhase),
      HANDOVER_RECORD_COLUMN("object_weight", "N", r.objectWeight),
  };
  const std::vector<TelemetryColumn> perRobot{
      HANDOVER_ROBOT_COLUMN("f0_fx", "N", r.wrench[0][0]),
      HANDOVER_ROBOT_COLUMN("f0_fy", "N", r.wrench[0][1]),
      HANDOVER_ROBOT_COLUMN("f0_fz", "N", r.wrench[0][2]),
      HANDOVER_ROBOT_COLUMN("f0_tx", "N*m", r.wrench[0][3]),
      HANDOVER_ROBOT_COLUMN("f0_ty", "N*m", r.wrench[0][4]),
      HANDOVER_ROBOT_COLUMN("f0_tz", "N*m", r.wrench[0][5]),
      HANDOVER_ROBOT_COLUMN("f1_fx", "N", r.wrench[1][0]),
      HANDOVER_ROBOT_COLUMN("f1_fy", "N", r.wrench[1][1]),
      HANDOVER_ROBOT_COLUMN("f1_fz", "N", r.wrench[1][2]),
      HANDOVER_ROBOT_COLUMN("f1_tx", "N*m", r.wrench[1][3]),
      HANDOVER_ROBOT_COLUMN("f1_ty", "N*m", r.wrench[1][4]),
      HANDOVER_ROBOT_COLUMN("f1_tz", "N*m", r.wrench[1][5]),
      HANDOVER_ROBOT_COLUMN("sensor_stamp", "s", r.sensorStamp),
      HANDOVER_ROBOT_COLUMN("sensor_sequence", "1", r.sensorSequence),
      HANDOVER_ROBOT_COLUMN("sensor_status", "1", r.sensorStatus),
      HANDOVER_ROBOT_COLUMN("sample_fresh", "1", r.sampleFresh),
      HANDOVER_ROBOT_COLUMN("f0_cor", "1", r.fingerCor[0]),
      HANDOVER_ROBOT_COLUMN("f1_cor", "1", r.fingerCor[1]),
      HANDOVER_ROBOT_COLUMN("grip_force", "N", r.gripForce),
      HANDOVER_ROBOT_COLUMN("tangential_force", "N", r.tangentialForce),
      HANDOVER_ROBOT_COLUMN("torsion", "N*m", r.torsion),
      HANDOVER_ROBOT_COLUMN("min_grip_force", "N", r.minGripForce),
      HANDOVER_ROBOT_COLUMN("slip_velocity", "rad/s", r.slipVelocity),
      HANDOVER_ROBOT_COLUMN("virtual_slip_velocity", "rad/s", r.virtualSlipVelocity),
      HANDOVER_ROBOT_COLUMN("virtual_angle", "rad", r.virtualAngle),
      HANDOVER_ROBOT_COLUMN("vertical_force", "N", r.verticalForce),
      HANDOVER_ROBOT_COLUMN("pull_force", "N", r.pullForce),
      HANDOVER_ROBOT_COLUMN("estimate_valid", "1", r.estimateValid),
      HANDOVER_ROBOT_COLUMN("fsm_state", "1", r.fsmState),
      HANDOVER_ROBOT_COLUMN("grip_mode", "1", r.gripMode),
      HANDOVER_ROBOT_COLUMN("arm_motion", "1", r.armMotion),
      HANDOVER_ROBOT_COLUMN("servo_enabled", "1", r.servoEnabled),
      HANDOVER_ROBOT_COLUMN("fault_hold", "1", r.faultHold),
      HANDOVER_ROBOT_COLUMN("grip_reference", "N", r.gripReference),
      HANDOVER_ROBOT_COLUMN("dynamic_force", "N", r.dynamicForce),
      HANDOVER_ROBOT_COLUMN("servo_error", "m", r.servoError),
      HANDOVER_ROBOT_COLUMN("vision_frames", "1", r.visionFrames),
      HANDOVER_ROBOT_COLUMN("vision_grasp_reached", "1", r.visionGraspReached),
      HANDOVER_ROBOT_COLUMN("vision_stale", "1", r.visionStale),
      HANDOVER_ROBOT_COLUMN("vision_stale_ticks", "1", r.visionStaleTicks),
      HANDOVER_ROBOT_COLUMN("gripper_width", "m", r.gripperWidth),
      HANDOVER_ROBOT_COLUMN("gripper_force", "N", r.gripperMeasuredForce),
      HANDOVER_ROBOT_COLUMN("arm_x", "m", r.armPosition[0]),
      HANDOVER_ROBOT_COLUMN("arm_y", "m", r.armPosition[1]),
      HANDOVER_ROBOT_COLUMN("arm_z", "m", r.armPosition[2]),
      HANDOVER_ROBOT_COLUMN("arm_qw", "1", r.armOrientation[0]),
      HANDOVER_ROBOT_COLUMN("arm_qx", "1", r.armOrientation[1]),
      HANDOVER_ROBOT_COLUMN("arm_qy", "1", r.armOrientation[2]),
      HANDOVER_ROBOT_COLUMN("arm_qz", "1", r.armOrientation[3]),
      HANDOVER_ROBOT_COLUMN("true_grip_force", "N", r.trueGripForce),
      HANDOVER_ROBOT_COLUMN("true_slip_speed", "m/s", r.trueSlipSpeed),
      HANDOVER_ROBOT_COLUMN("true_slip_rate", "rad/s", r.trueSlipRate),
      HANDOVER_ROBOT_COLUMN("true_min_grip_force", "N", r.trueMinGripForce),
      HANDOVER_ROBOT_COLUMN("true_contact", "1", r.trueContact),
      HANDOVER_ROBOT_COLUMN("true_support", "N", r.trueSupport),
      HANDOVER_ROBOT_COLUMN("machine", "1", r.machine),
      HANDOVER_ROBOT_COLUMN("hold_reason", "1", r.holdReason),
      HANDOVER_ROBOT_COLUMN("guard_noise", "N", r.guardNoise),
      HANDOVER_ROBOT_COLUMN("noise_refusal", "1", r.noiseRefusal),
      HANDOVER_ROBOT_COLUMN("input_valid", "1", r.inputValid),
      HANDOVER_ROBOT_COLUMN("vision_valid", "1", r.visionValid),
      HANDOVER_ROBOT_COLUMN("servo_trajectory_ended", "1", r.servoTrajectoryEnded),
      HANDOVER_ROBOT_COLUMN("arm_motion_id", "1", r.armMotionId),
      HANDOVER_ROBOT_COLUMN("completed_motion_id", "1", r.completedMotionId),
      HANDOVER_ROBOT_COLUMN("retreat_x", "1", r.retreatDirection[0]),
      HANDOVER_ROBOT_COLUMN("retreat_y", "1", r.retreatDirection[1]),
      HANDOVER_ROBOT_COLUMN("retreat_z", "1", r.retreatDirection[2]),
      HANDOVER_ROBOT_COLUMN("regrasp_x", "1", r.regraspDirection[0]),
      HANDOVER_ROBOT_COLUMN("regrasp_y", "1", r.regraspDirection[1]),
      HANDOVER_ROBOT_COLUMN("regrasp_z", "1", r.regraspDirection[2]),
      HANDOVER_ROBOT_COLUMN("present_dx", "m", r.presentDisplacement[0]),
      HANDOVER_ROBOT_COLUMN("present_dy", "m", r.presentDisplacement[1]),
      HANDOVER_ROBOT_COLUMN("present_dz", "m", r.presentDisplacement[2]),
      HANDOVER_ROBOT_COLUMN("f0_normal_force", "N", r.fingerNormalForce[0]),
      HANDOVER_ROBOT_COLUMN("f1_normal_force", "N", r.fingerNormalForce[1]),
      HANDOVER_ROBOT_COLUMN("f0_ls_force", "1", r.fingerNormalisedForce[0]),
      HANDOVER_ROBOT_COLUMN("f1_ls_force", "1", r.fingerNormalisedForce[1]),
      HANDOVER_ROBOT_COLUMN("f0_ls_torque", "1", r.fingerNormalisedTorque[0]),
      HANDOVER_ROBOT_COLUMN("f1_ls_torque", "1", r.fingerNormalisedTorque[1]),
      HANDOVER_ROBOT_COLUMN("f0_min_grip_force", "N", r.fingerMinGripForce[0]),
      HANDOVER_ROBOT_COLUMN("f1_min_grip_force", "N", r.fingerMinGripForce[1]),
      HANDOVER_ROBOT_COLUMN("f0_ls_loaded", "1", r.fingerLoaded[0]),
      HANDOVER_ROBOT_COLUMN("f1_ls_loaded", "1", r.fingerLoaded[1]),
      HANDOVER_ROBOT_COLUMN("f0_ls_inside", "1", r.fingerInside[0]),
      HANDOVER_ROBOT_COLUMN("f1_ls_inside", "1", r.fingerInside[1]),
      HANDOVER_ROBOT_COLUMN("initial_vertical_force", "N", r.initialVerticalForce),
      HANDOVER_ROBOT_COLUMN("initial_grip_force", "N", r.initialGripForce),
      HANDOVER_ROBOT_COLUMN("vision_stamp", "s", r.visionStamp),
      HANDOVER_ROBOT_COLUMN("grasping", "1", r.grasping),
      HANDOVER_ROBOT_COLUMN("rejected_sample", "1", r.rejectedSample),
  };
  for (int robot = 0; robot < robotCount && robot < kMaxRobots; ++robot) {
    for (TelemetryColumn column : perRobot) {
      // Built piecewise: g++ 12 at -O3 warns falsely (-Wrestrict) on chained operator+.
      std::string prefix = "r";
      prefix += std::to_string(robot);
      prefix += '.';
      column.name.insert(0, prefix);
      column.robot = robot;
      columns.push_back(std::move(column));
    }
  }
  return columns;
}

}  // namespace handover::app
