// Scenario files resources/scenarios/*.json: the versioned description of a simulated handover
// (task, object, robots, partners and their timings, noise, seed, duration), validated field by
// field and resolved against the object database into a drivers::sim::ScenarioSpec.
#pragma once

#include <QJsonObject>
#include <QString>

#include "app/config/json_fields.hpp"
#include "app/config/object_database.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

constexpr int kScenarioVersion = 1;

// Throws ConfigError naming the file, the field's path, the value and what is allowed: for an
// unreadable or malformed file, a missing or unknown field, a wrong type, a value out of range,
// an unknown object or robot, or times that do not fit the duration.
drivers::sim::ScenarioSpec loadScenario(const QString& path, const ObjectDatabase& objects);
// The same for a scenario already read (or composed, config/scenario_catalog.hpp); `origin`
// stands for the file in messages.
drivers::sim::ScenarioSpec loadScenario(const QJsonObject& json, const QString& origin,
                                        const ObjectDatabase& objects);

}  // namespace handover::app
