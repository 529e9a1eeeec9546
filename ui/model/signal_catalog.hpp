// The signals the window shows, per robot: what each is (symbol, description, unit, the paper's
// equation), which plot row draws it, its colour, and how it is read from a telemetry record.
// The one table the signal store, the plots, the legend and the cursor readout share.
#pragma once

#include <QColor>
#include <QString>
#include <Qt>
#include <string>
#include <vector>

#include "app/runtime/machine_kind.hpp"
#include "app/runtime/telemetry.hpp"

namespace handover::ui {

// The rows of the time plots (one column per robot), top to bottom.
enum class PlotRow : int { Forces = 0, Torque, Slip, Servo, None };
constexpr int kPlotRowCount = 4;
const char* plotRowTitle(PlotRow row);  // "forces", …

enum class SignalId : int {
  // plotted
  GripForce = 0,
  GripReference,
  MinGripForce,
  TangentialForce,
  PullForce,
  VerticalForce,
  Torsion,
  SlipVelocity,
  VirtualSlipVelocity,
  VirtualAngle,
  ServoError,
  // read by the limit-surface view and the cursor, not plotted against time
  Finger0NormalForce,
  Finger1NormalForce,
  Finger0LsForce,
  Finger1LsForce,
  Finger0LsTorque,
  Finger1LsTorque,
  Finger0Cor,
  Finger1Cor,
  Finger0MinGripForce,
  Finger1MinGripForce,
  Finger0Loaded,
  Finger1Loaded,
  Finger0Inside,
  Finger1Inside,
  InitialVerticalForce,
  // cursor only (the plant's truth in simulation, the devices' readings)
  GripperWidth,
  ArmX,
  ArmZ,
  TrueGripForce,
  TrueMinGripForce,
  TrueSlipRate,
  Count
};
constexpr int kSignalCount = static_cast<int>(SignalId::Count);

struct SignalInfo {
  SignalId id;
  const char* symbol;       // as the paper writes it ("f_n", "ω", "‖e‖")
  const char* description;  // "measured grip force (sum of both fingers)"
  const char* unit;         // display unit ("N", "mm")
  double scale;             // telemetry value × scale = display value (m → mm: 1000)
  PlotRow row;              // None: not drawn against time
  bool rightAxis;           // drawn on the row's right axis (ϑ_g in rad beside ω)
  QColor color;
  Qt::PenStyle style;
  double (*read)(const app::RobotTelemetry& robot);
};

const SignalInfo& signalInfo(SignalId id);
const std::vector<SignalInfo>& signalTable();  // every signal, in SignalId order

// Whether a robot running these machines shows the signal (ω_g and ϑ_g only for the R2R giver,
// ‖e‖ only for a robot that servos).
bool signalShownFor(SignalId id, const std::vector<app::MachineKind>& machines);

// The state machines each robot of a task runs, in order ("h2r+r2h": robot 0 {H2R, R2H}).
std::vector<std::vector<app::MachineKind>> machinesOfTask(const std::string& task, int robots);

// A machine's state name from the telemetry's fsm_state (e.g. R2H 2 → "Sharing").
const char* machineStateName(app::MachineKind machine, int state);
int machineStateCount(app::MachineKind machine);

}  // namespace handover::ui
