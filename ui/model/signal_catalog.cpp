// The signal table: symbols and units as the paper writes them, colours from the Okabe–Ito
// palette (distinguishable with the common colour-vision deficiencies).
#include "ui/model/signal_catalog.hpp"

#include <array>

#include "core/fsm/handover_fsm.hpp"

namespace handover::ui {
namespace {

using app::RobotTelemetry;

// Okabe–Ito.
const QColor kBlack(0, 0, 0);
const QColor kOrange(230, 159, 0);
const QColor kSkyBlue(86, 180, 233);
const QColor kGreen(0, 158, 115);
const QColor kBlue(0, 114, 178);
const QColor kVermillion(213, 94, 0);
const QColor kPurple(204, 121, 167);
const QColor kGrey(110, 110, 110);

#define HANDOVER_SIGNAL(id, symbol, description, unit, scale, row, right, color, style, expr) \
  SignalInfo {                                                                                \
    SignalId::id, symbol, description, unit, scale, PlotRow::row, right, color, style,        \
        [](const RobotTelemetry& r) -> double { return static_cast<double>(expr); }           \
  }

std::vector<SignalInfo> makeTable() {
  return {
      HANDOVER_SIGNAL(GripForce, "f_n",
                      "measured grip force, sum of both fingers (docs/method.md §1)", "N", 1.0,
                      Forces, false, kBlack, Qt::SolidLine, r.gripForce),
      HANDOVER_SIGNAL(GripReference, "f_n,ref", "grip force reference of the grip controller", "N",
                      1.0, Forces, false, kBlue, Qt::DashLine, r.gripReference),
      HANDOVER_SIGNAL(MinGripForce, "f_nLS", "minimum grip force to hold the load (Eq. 8)", "N",
                      1.0, Forces, false, kVermillion, Qt::SolidLine, r.minGripForce),
      HANDOVER_SIGNAL(TangentialForce, "f_t", "tangential load, sum of both fingers", "N", 1.0,
                      Forces, false, kSkyBlue, Qt::SolidLine, r.tangentialForce),
      HANDOVER_SIGNAL(PullForce, "f_pull", "load along the pulling direction (Eqs. 16, 17, 19)",
                      "N", 1.0, Forces, false, kGreen, Qt::SolidLine, r.pullForce),
      HANDOVER_SIGNAL(VerticalForce, "f_z^w", "object load along world z (Eqs. 14–16)", "N", 1.0,
                      Forces, false, kPurple, Qt::SolidLine, r.verticalForce),
      HANDOVER_SIGNAL(Torsion, "τ_n", "torsional moment τ_n,0 − τ_n,1", "N·m", 1.0, Torque, false,
                      kBlue, Qt::SolidLine, r.torsion),
      HANDOVER_SIGNAL(SlipVelocity, "ω", "slip velocity of the observer (Eqs. 9–11)", "rad/s", 1.0,
                      Slip, false, kBlue, Qt::SolidLine, r.slipVelocity),
      HANDOVER_SIGNAL(VirtualSlipVelocity, "ω_g", "virtual slip velocity, μ·κ (Eq. 18)", "rad/s",
                      1.0, Slip, false, kOrange, Qt::SolidLine, r.virtualSlipVelocity),
      HANDOVER_SIGNAL(VirtualAngle, "ϑ_g", "virtual slip angle ∫ω_g dt (Eq. 18)", "rad", 1.0, Slip,
                      true, kVermillion, Qt::SolidLine, r.virtualAngle),
      HANDOVER_SIGNAL(ServoError, "‖e‖", "visual servo error (Eq. 1)", "mm", 1000.0, Servo, false,
                      kBlue, Qt::SolidLine, r.servoError),
      HANDOVER_SIGNAL(Finger0NormalForce, "f_n,0", "finger 0 normal force", "N", 1.0, None, false,
                      kBlack, Qt::SolidLine, r.fingerNormalForce[0]),
      HANDOVER_SIGNAL(Finger1NormalForce, "f_n,1", "finger 1 normal force", "N", 1.0, None, false,
                      kBlack, Qt::SolidLine, r.fingerNormalForce[1]),
      HANDOVER_SIGNAL(Finger0LsForce, "f_t,0 / μf_n,0", "finger 0 tangential load / μ·f_n", "1",
                      1.0, None, false, kBlack, Qt::SolidLine, r.fingerNormalisedForce[0]),
      HANDOVER_SIGNAL(Finger1LsForce, "f_t,1 / μf_n,1", "finger 1 tangential load / μ·f_n", "1",
                      1.0, None, false, kBlack, Qt::SolidLine, r.fingerNormalisedForce[1]),
      HANDOVER_SIGNAL(Finger0LsTorque, "τ_n,0 / τ_max,0", "finger 0 torsion / τ_nmax (Eq. 8)", "1",
                      1.0, None, false, kBlack, Qt::SolidLine, r.fingerNormalisedTorque[0]),
      HANDOVER_SIGNAL(Finger1LsTorque, "τ_n,1 / τ_max,1", "finger 1 torsion / τ_nmax (Eq. 8)", "1",
                      1.0, None, false, kBlack, Qt::SolidLine, r.fingerNormalisedTorque[1]),
      HANDOVER_SIGNAL(Finger0Cor, "c_0 / ρ_0", "finger 0 centre of rotation / ρ", "1", 1.0, None,
                      false, kBlack, Qt::SolidLine, r.fingerCor[0]),
      HANDOVER_SIGNAL(Finger1Cor, "c_1 / ρ_1", "finger 1 centre of rotation / ρ", "1", 1.0, None,
                      false, kBlack, Qt::SolidLine, r.fingerCor[1]),
      HANDOVER_SIGNAL(Finger0MinGripForce, "f_nLS,0", "finger 0 minimum grip force", "N", 1.0, None,
                      false, kBlack, Qt::SolidLine, r.fingerMinGripForce[0]),
      HANDOVER_SIGNAL(Finger1MinGripForce, "f_nLS,1", "finger 1 minimum grip force", "N", 1.0, None,
                      false, kBlack, Qt::SolidLine, r.fingerMinGripForce[1]),
      HANDOVER_SIGNAL(Finger0Loaded, "loaded_0", "finger 0 carries a load (LS defined)", "1", 1.0,
                      None, false, kBlack, Qt::SolidLine, r.fingerLoaded[0]),
      HANDOVER_SIGNAL(Finger1Loaded, "loaded_1", "finger 1 carries a load (LS defined)", "1", 1.0,
                      None, false, kBlack, Qt::SolidLine, r.fingerLoaded[1]),
      HANDOVER_SIGNAL(Finger0Inside, "inside_0", "finger 0 load inside its limit surface", "1", 1.0,
                      None, false, kBlack, Qt::SolidLine, r.fingerInside[0]),
      HANDOVER_SIGNAL(Finger1Inside, "inside_1", "finger 1 load inside its limit surface", "1", 1.0,
                      None, false, kBlack, Qt::SolidLine, r.fingerInside[1]),
      HANDOVER_SIGNAL(InitialVerticalForce, "f_z,i^w", "f_z^w captured at the end of R2H Init", "N",
                      1.0, None, false, kPurple, Qt::SolidLine, r.initialVerticalForce),
      HANDOVER_SIGNAL(GripperWidth, "width", "gripper opening", "mm", 1000.0, None, false, kGrey,
                      Qt::SolidLine, r.gripperWidth),
      HANDOVER_SIGNAL(ArmX, "arm x", "gripper position, world x", "mm", 1000.0, None, false, kGrey,
                      Qt::SolidLine, r.armPosition[0]),
      HANDOVER_SIGNAL(ArmZ, "arm z", "gripper position, world z (up)", "mm", 1000.0, None, false,
                      kGrey, Qt::SolidLine, r.armPosition[2]),
      HANDOVER_SIGNAL(TrueGripForce, "f_n (truth)", "the plant's true grip force", "N", 1.0, None,
                      false, kGrey, Qt::SolidLine, r.trueGripForce),
      HANDOVER_SIGNAL(TrueMinGripForce, "f_n,min (truth)", "the plant's true minimum grip", "N",
                      1.0, None, false, kGrey, Qt::SolidLine, r.trueMinGripForce),
      HANDOVER_SIGNAL(TrueSlipRate, "slip rate (truth)",
                      "the object's true rotation in the fingers", "rad/s", 1.0, None, false, kGrey,
                      Qt::SolidLine, r.trueSlipRate),
  };
}

#undef HANDOVER_SIGNAL

bool runs(const std::vector<app::MachineKind>& machines, app::MachineKind kind) {
  for (const app::MachineKind m : machines) {
    if (m == kind) return true;
  }
  return false;
}

}  // namespace

const char* plotRowTitle(PlotRow row) {
  switch (row) {
    case PlotRow::Forces:
      return "forces";
    case PlotRow::Torque:
      return "torsion";
    case PlotRow::Slip:
      return "slip";
    case PlotRow::Servo:
      return "servo error";
    case PlotRow::None:
      break;
  }
  return "";
}

const std::vector<SignalInfo>& signalTable() {
  static const std::vector<SignalInfo> table = makeTable();
  return table;
}

const SignalInfo& signalInfo(SignalId id) {
  return signalTable()[static_cast<std::size_t>(id)];
}

bool signalShownFor(SignalId id, const std::vector<app::MachineKind>& machines) {
  using app::MachineKind;
  switch (id) {
    case SignalId::VirtualSlipVelocity:
    case SignalId::VirtualAngle:
      return runs(machines, MachineKind::R2RGiver);
    case SignalId::ServoError:
      return runs(machines, MachineKind::H2R) || runs(machines, MachineKind::R2RReceiver);
    default:
      return true;
  }
}

std::vector<std::vector<app::MachineKind>> machinesOfTask(const std::string& task, int robots) {
  using app::MachineKind;
  std::vector<std::vector<MachineKind>> machines(static_cast<std::size_t>(robots));
  if (robots == 0) return machines;
  if (task == "h2r") {
    machines[0] = {MachineKind::H2R};
  } else if (task == "r2h") {
    machines[0] = {MachineKind::R2H};
  } else if (task == "h2r+r2h") {
    machines[0] = {MachineKind::H2R, MachineKind::R2H};
  } else if (task == "r2r") {
    machines[0] = {MachineKind::R2RReceiver};
    if (robots > 1) machines[1] = {MachineKind::R2RGiver};
  }
  return machines;
}

const char* machineStateName(app::MachineKind machine, int state) {
  namespace fsm = core::fsm;
  using app::MachineKind;
  if (state < 0 || state >= machineStateCount(machine)) return "?";
  const auto s = static_cast<std::uint8_t>(state);
  switch (machine) {
    case MachineKind::H2R:
      return fsm::stateName(static_cast<fsm::H2rState>(s));
    case MachineKind::R2H:
      return fsm::stateName(static_cast<fsm::R2hState>(s));
    case MachineKind::R2RGiver:
      return fsm::stateName(static_cast<fsm::R2rGiverState>(s));
    case MachineKind::R2RReceiver:
      return fsm::stateName(static_cast<fsm::R2rReceiverState>(s));
    case MachineKind::None:
      break;
  }
  return "—";
}

int machineStateCount(app::MachineKind machine) {
  namespace fsm = core::fsm;
  using app::MachineKind;
  switch (machine) {
    case MachineKind::H2R:
      return static_cast<int>(fsm::H2rState::Holding) + 1;
    case MachineKind::R2H:
      return static_cast<int>(fsm::R2hState::End) + 1;
    case MachineKind::R2RGiver:
      return static_cast<int>(fsm::R2rGiverState::End) + 1;
    case MachineKind::R2RReceiver:
      return static_cast<int>(fsm::R2rReceiverState::End) + 1;
    case MachineKind::None:
      break;
  }
  return 0;
}

}  // namespace handover::ui
