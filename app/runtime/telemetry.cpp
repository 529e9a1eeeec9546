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
#define HANDOVER_FIELD(type, member, dims, init, doc)
#define HANDOVER_COLUMN(name, unit, field, source) HANDOVER_ROBOT_COLUMN(name, unit, r.field),
#define HANDOVER_TASK_COLUMN(name, unit, field) HANDOVER_ROBOT_COLUMN(name, unit, r.field),
#include "app/runtime/robot_telemetry_fields.def"
#undef HANDOVER_FIELD
#undef HANDOVER_COLUMN
#undef HANDOVER_TASK_COLUMN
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
