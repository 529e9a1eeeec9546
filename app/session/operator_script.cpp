// Operator scripts: parsing, the seeded random operator, the text form and the player.
#include "app/session/operator_script.hpp"

#include <QString>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace handover::app {
namespace {

[[noreturn]] void refuseScript(const std::string& message) {
  throw ConfigError(message);
}

std::string scriptTrimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

// A number that is the whole text, or false.
bool parseScriptNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(value);
}

std::string scriptNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// splitmix64: a small, well-mixed generator whose stream is the same on every platform.
class ScriptRandom {
 public:
  explicit ScriptRandom(std::uint64_t seed)
      : state_(seed * 0x9E3779B97F4A7C15ull + 0x5DEECE66Dull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double probability) { return uniform(0.0, 1.0) < probability; }

 private:
  std::uint64_t state_;
};

// The six threshold sliders of the window (Eqs. 14–20).
constexpr std::array<const char*, 6> kThresholdKeys{
    "fsm.lift_threshold",          "fsm.pull_threshold", "fsm.virtual_angle_threshold",
    "fsm.slip_velocity_threshold", "fsm.share_ratio",    "fsm.withdraw_ratio"};

}  // namespace

const char* operatorActionName(OperatorAction::Kind kind) {
  switch (kind) {
    case OperatorAction::Kind::Hold:
      return "hold";
    case OperatorAction::Kind::Resume:
      return "resume";
    case OperatorAction::Kind::EmergencyStop:
      return "estop";
    case OperatorAction::Kind::Stop:
      return "stop";
    case OperatorAction::Kind::Set:
      return "set";
  }
  return "unknown";
}

WorkerCommand operatorCommand(OperatorAction::Kind kind) {
  WorkerCommand command;
  switch (kind) {
    case OperatorAction::Kind::Hold:
      command.kind = WorkerCommand::Kind::Hold;
      break;
    case OperatorAction::Kind::Resume:
      command.kind = WorkerCommand::Kind::Resume;
      break;
    case OperatorAction::Kind::EmergencyStop:
      command.kind = WorkerCommand::Kind::EmergencyStop;
      break;
    case OperatorAction::Kind::Stop:
    case OperatorAction::Kind::Set:
      command.kind = WorkerCommand::Kind::Stop;
      break;
  }
  return command;
}

void OperatorScript::add(OperatorAction action, const ParameterSchema& schema,
                         core::ControlParameters& current) {
  if (action.kind == OperatorAction::Kind::Set) {
    const QString origin = QStringLiteral("--operator: set:") + QString::fromStdString(action.key);
    const ParameterSpec* spec = schema.find(action.key);
    if (spec != nullptr && !spec->live) {
      refuseScript(origin.toStdString() +
                   ": this parameter cannot change while a task runs (\"live\": "
                   "false in resources/parameters.json)");
    }
    schema.set(current, action.key, action.value, origin);
    ParameterSchema::checkConsistency(current, origin);
  }
  actions_.push_back(std::move(action));
  snapshots_.push_back(current);
}

OperatorScript OperatorScript::parse(const std::string& text, const ParameterSchema& schema,
                                     const core::ControlParameters& base) {
  std::vector<OperatorAction> parsed;
  std::size_t start = 0;
  int item = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string entry = scriptTrimmed(std::string_view(text).substr(start, comma - start));
    start = comma + 1;
    ++item;
    if (entry.empty()) {
      if (comma >= text.size() && item > 1) break;  // a trailing comma
      refuseScript("--operator: item " + std::to_string(item) +
                   " is empty; expected ACTION@TIME (ACTION: hold, resume, estop, stop or "
                   "set:KEY=VALUE), items separated by commas");
    }
    const std::string where = "--operator: item " + std::to_string(item) + " \"" + entry + "\"";
    const std::size_t at = entry.rfind('@');
    if (at == std::string::npos) {
      refuseScript(where + ": no time; expected ACTION@TIME, e.g. hold@7.5");
    }
    OperatorAction action;
    const std::string timeText = scriptTrimmed(std::string_view(entry).substr(at + 1));
    if (!parseScriptNumber(timeText, action.time) || action.time < 0.0) {
      refuseScript(where + ": time \"" + timeText + "\" is not a number of seconds >= 0");
    }
    const std::string verb = scriptTrimmed(std::string_view(entry).substr(0, at));
    if (verb == "hold") {
      action.kind = OperatorAction::Kind::Hold;
    } else if (verb == "resume") {
      action.kind = OperatorAction::Kind::Resume;
    } else if (verb == "estop") {
      action.kind = OperatorAction::Kind::EmergencyStop;
    } else if (verb == "stop") {
      action.kind = OperatorAction::Kind::Stop;
    } else if (verb.rfind("set:", 0) == 0) {
      action.kind = OperatorAction::Kind::Set;
      const std::string assignment = verb.substr(4);
      const std::size_t equals = assignment.find('=');
      if (equals == std::string::npos) {
        refuseScript(where + ": expected set:KEY=VALUE, e.g. set:fsm.lift_threshold=1.5@9");
      }
      action.key = scriptTrimmed(std::string_view(assignment).substr(0, equals));
      const std::string valueText = scriptTrimmed(std::string_view(assignment).substr(equals + 1));
      if (!parseScriptNumber(valueText, action.value)) {
        refuseScript(where + ": value \"" + valueText + "\" is not a number");
      }
      if (schema.find(action.key) == nullptr) {
        refuseScript(where + ": unknown parameter \"" + action.key +
                     "\"; see resources/parameters.json for the keys");
      }
    } else {
      refuseScript(where + ": unknown action \"" + verb +
                   "\"; allowed: hold, resume, estop, stop, set:KEY=VALUE");
    }
    parsed.push_back(std::move(action));
  }
  // In time order; items at the same time keep the order they were written in.
  std::stable_sort(
      parsed.begin(), parsed.end(),
      [](const OperatorAction& a, const OperatorAction& b) { return a.time < b.time; });
  OperatorScript script;
  core::ControlParameters current = base;
  for (OperatorAction& action : parsed) script.add(std::move(action), schema, current);
  return script;
}

OperatorScript OperatorScript::random(std::uint64_t seed, double duration,
                                      const ParameterSchema& schema,
                                      const core::ControlParameters& base) {
  ScriptRandom random(seed);
  std::vector<OperatorAction> drawn;
  const double end = std::max(duration, 1.0);
  const int holds = random.integer(2, 6);
  for (int i = 0; i < holds; ++i) {
    OperatorAction hold;
    hold.kind = OperatorAction::Kind::Hold;
    hold.time = random.uniform(0.0, end);
    OperatorAction resume;
    resume.kind = OperatorAction::Kind::Resume;
    // Short taps and long pauses alike: log-uniform between 0.05 and 4 s.
    resume.time = hold.time + std::exp(random.uniform(std::log(0.05), std::log(4.0)));
    drawn.push_back(hold);
    drawn.push_back(resume);
  }
  if (random.chance(0.15)) {
    OperatorAction estop;
    estop.kind = OperatorAction::Kind::EmergencyStop;
    estop.time = random.uniform(0.0, end);
    drawn.push_back(estop);
  }
  if (random.chance(0.1)) {
    OperatorAction stop;
    stop.kind = OperatorAction::Kind::Stop;
    stop.time = random.uniform(0.3 * end, end);
    drawn.push_back(stop);
  }
  std::vector<OperatorAction> moves;
  const int sliderMoves = random.integer(0, 3);
  for (int i = 0; i < sliderMoves; ++i) {
    OperatorAction set;
    set.kind = OperatorAction::Kind::Set;
    set.time = random.uniform(0.0, end);
    set.key = kThresholdKeys[static_cast<std::size_t>(
        random.integer(0, static_cast<int>(kThresholdKeys.size()) - 1))];
    set.value = random.uniform(0.75, 1.25);  // a factor until the value in force is known
    moves.push_back(set);
  }
  drawn.insert(drawn.end(), moves.begin(), moves.end());
  std::stable_sort(
      drawn.begin(), drawn.end(),
      [](const OperatorAction& a, const OperatorAction& b) { return a.time < b.time; });

  OperatorScript script;
  core::ControlParameters current = base;
  for (OperatorAction& action : drawn) {
    if (action.kind == OperatorAction::Kind::Set) {
      const ParameterSpec* spec = schema.find(action.key);
      if (spec == nullptr) continue;
      const double now = current.*(core::findParameterBinding(action.key)->member);
      // To a thousandth, as the slider's spin box shows it.
      double value = std::clamp(now * action.value, spec->min, spec->max);
      action.value = std::clamp(std::round(value * 1000.0) / 1000.0, spec->min, spec->max);
      core::ControlParameters trial = current;
      trial.*(core::findParameterBinding(action.key)->member) = action.value;
      if (!(trial.shareRatio < trial.withdrawRatio)) continue;  // not a move a slider allows
    }
    script.add(std::move(action), schema, current);
  }
  return script;
}

std::string OperatorScript::text() const {
  std::string out;
  for (const OperatorAction& action : actions_) {
    if (!out.empty()) out += ",";
    out += operatorActionName(action.kind);
    if (action.kind == OperatorAction::Kind::Set) {
      out += ":" + action.key + "=" + scriptNumber(action.value);
    }
    out += "@" + scriptNumber(action.time);
  }
  return out;
}

void OperatorScriptPlayer::beforeTick(TickTask& task,
                                      const std::function<void(const RuntimeEvent&)>& onEvent) {
  if (script_ == nullptr) return;
  const std::vector<OperatorAction>& actions = script_->actions();
  while (next_ < actions.size() && actions[next_].time <= task.time() + 1e-9) {
    const OperatorAction& action = actions[next_];
    if (action.kind == OperatorAction::Kind::Set) {
      task.adopt(script_->parametersAfter(next_), ++version_);
      if (onEvent) {
        RuntimeEvent event;
        event.kind = RuntimeEvent::Kind::ParametersAdopted;
        event.time = task.time();
        event.parameterVersion = version_;
        onEvent(event);
      }
    } else {
      task.command(operatorCommand(action.kind));
    }
    ++next_;
  }
}

}  // namespace handover::app
