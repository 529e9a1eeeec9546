// Reading JSON configuration files with precise error messages.
#include "app/config/json_fields.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <cmath>

namespace handover::app {
namespace {

QString typeName(const QJsonValue& value) {
  switch (value.type()) {
    case QJsonValue::Null:
      return QStringLiteral("null");
    case QJsonValue::Bool:
      return QStringLiteral("a boolean");
    case QJsonValue::Double:
      return QStringLiteral("a number");
    case QJsonValue::String:
      return QStringLiteral("a string");
    case QJsonValue::Array:
      return QStringLiteral("an array");
    case QJsonValue::Object:
      return QStringLiteral("an object");
    case QJsonValue::Undefined:
      break;
  }
  return QStringLiteral("undefined");
}

QString describe(const QJsonValue& value) {
  switch (value.type()) {
    case QJsonValue::Double:
      return formatNumber(value.toDouble());
    case QJsonValue::String:
      return QLatin1Char('"') + value.toString() + QLatin1Char('"');
    case QJsonValue::Bool:
      return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    default:
      return typeName(value);
  }
}

}  // namespace

QString formatNumber(double value) {
  return QString::number(value, 'g', 10);
}

QByteArray readFileBytes(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    throw ConfigError(
        (path + QStringLiteral(": cannot be read (") + file.errorString() + QStringLiteral(")"))
            .toStdString());
  }
  return file.readAll();
}

QJsonObject readJsonObjectFile(const QString& path) {
  const QByteArray bytes = readFileBytes(path);
  QJsonParseError error{};
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  if (error.error != QJsonParseError::NoError) {
    throw ConfigError((path + QStringLiteral(": not valid JSON at character ") +
                       QString::number(error.offset) + QStringLiteral(": ") + error.errorString())
                          .toStdString());
  }
  if (!document.isObject()) {
    throw ConfigError(
        (path + QStringLiteral(": the top level must be a JSON object")).toStdString());
  }
  return document.object();
}

QString JsonFields::keyPath(const QString& key) const {
  return path_.isEmpty() ? key : path_ + QLatin1Char('.') + key;
}

void JsonFields::fail(const QString& key, const QString& what) const {
  throw ConfigError(
      (file_ + QStringLiteral(": ") + keyPath(key) + QStringLiteral(": ") + what).toStdString());
}

QJsonValue JsonFields::required(const QString& key, const char* expectedType) const {
  const auto it = object_.constFind(key);
  if (it == object_.constEnd()) {
    fail(key, QStringLiteral("missing; expected ") + QLatin1String(expectedType));
  }
  return *it;
}

double JsonFields::number(const QString& key, double min, double max) const {
  return checkedNumber(required(key, "a number"), key, min, max);
}

double JsonFields::arrayNumber(const QJsonArray& array, const QString& key, int index, double min,
                               double max) const {
  return checkedNumber(array.at(index),
                       key + QLatin1Char('[') + QString::number(index) + QLatin1Char(']'), min,
                       max);
}

double JsonFields::checkedNumber(const QJsonValue& value, const QString& key, double min,
                                 double max) const {
  if (!value.isDouble()) {
    fail(key, QStringLiteral("is ") + describe(value) + QStringLiteral(", expected a number in [") +
                  formatNumber(min) + QStringLiteral(", ") + formatNumber(max) +
                  QStringLiteral("]"));
  }
  const double number = value.toDouble();
  if (!std::isfinite(number) || number < min || number > max) {
    fail(key, QStringLiteral("value ") + formatNumber(number) +
                  QStringLiteral(" is out of range; allowed [") + formatNumber(min) +
                  QStringLiteral(", ") + formatNumber(max) + QStringLiteral("]"));
  }
  return number;
}

double JsonFields::optionalNumber(const QString& key, double min, double max,
                                  double fallback) const {
  return has(key) ? number(key, min, max) : fallback;
}

bool JsonFields::optionalBoolean(const QString& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

void JsonFields::rejectUnknownKeys(std::initializer_list<const char*> allowed) const {
  for (auto it = object_.constBegin(); it != object_.constEnd(); ++it) {
    bool known = false;
    QString list;
    for (const char* name : allowed) {
      known = known || it.key() == QLatin1String(name);
      if (!list.isEmpty()) list += QStringLiteral(", ");
      list += QLatin1String(name);
    }
    if (!known) fail(it.key(), QStringLiteral("is not a known field; allowed: ") + list);
  }
}

std::string JsonFields::string(const QString& key) const {
  const QJsonValue value = required(key, "a string");
  if (!value.isString()) {
    fail(key, QStringLiteral("is ") + describe(value) + QStringLiteral(", expected a string"));
  }
  return value.toString().toStdString();
}

bool JsonFields::boolean(const QString& key) const {
  const QJsonValue value = required(key, "a boolean");
  if (!value.isBool()) {
    fail(key, QStringLiteral("is ") + describe(value) +
                  QStringLiteral(", expected a boolean (true or false)"));
  }
  return value.toBool();
}

JsonFields JsonFields::child(const QString& key) const {
  const QJsonValue value = required(key, "an object");
  if (!value.isObject()) {
    fail(key, QStringLiteral("is ") + describe(value) + QStringLiteral(", expected an object"));
  }
  return {file_, keyPath(key), value.toObject()};
}

QJsonArray JsonFields::array(const QString& key) const {
  const QJsonValue value = required(key, "an array");
  if (!value.isArray()) {
    fail(key, QStringLiteral("is ") + describe(value) + QStringLiteral(", expected an array"));
  }
  return value.toArray();
}

JsonFields JsonFields::element(const QJsonArray& array, const QString& key, int index) const {
  const QString path = keyPath(key) + QLatin1Char('[') + QString::number(index) + QLatin1Char(']');
  const QJsonValue value = array.at(index);
  if (!value.isObject()) {
    throw ConfigError((file_ + QStringLiteral(": ") + path + QStringLiteral(": is ") +
                       describe(value) + QStringLiteral(", expected an object"))
                          .toStdString());
  }
  return {file_, path, value.toObject()};
}

}  // namespace handover::app
