// Typed access to the fields of a JSON configuration file with errors that name the file, the
// key's path, the value found and what is allowed (DESIGN.md: errors at configuration time).
#pragma once

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace handover::app {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a whole file; throws ConfigError naming it when it cannot be read.
QByteArray readFileBytes(const QString& path);
// Reads a whole JSON file whose top level is an object. Throws ConfigError for an unreadable file
// or a syntax error (with the character offset).
QJsonObject readJsonObjectFile(const QString& path);

// One object of a configuration file, with its path for messages ("objects[2].friction.iiwa").
class JsonFields {
 public:
  JsonFields(QString file, QString path, QJsonObject object)
      : file_(std::move(file)), path_(std::move(path)), object_(std::move(object)) {}

  const QJsonObject& object() const { return object_; }
  QString keyPath(const QString& key) const;

  bool has(const QString& key) const { return object_.contains(key); }
  double number(const QString& key, double min, double max) const;
  std::string string(const QString& key) const;
  bool boolean(const QString& key) const;
  JsonFields child(const QString& key) const;
  QJsonArray array(const QString& key) const;
  JsonFields element(const QJsonArray& array, const QString& key, int index) const;
  // The number at array[index] of the array under key, in [min, max].
  double arrayNumber(const QJsonArray& array, const QString& key, int index, double min,
                     double max) const;

  // Optional fields: the default when absent, validated like the required ones when present.
  double optionalNumber(const QString& key, double min, double max, double fallback) const;
  bool optionalBoolean(const QString& key, bool fallback) const;
  // Fails on a key not in `allowed` (a typo must not be silently ignored).
  void rejectUnknownKeys(std::initializer_list<const char*> allowed) const;

  [[noreturn]] void fail(const QString& key, const QString& what) const;

 private:
  QJsonValue required(const QString& key, const char* expectedType) const;
  double checkedNumber(const QJsonValue& value, const QString& key, double min, double max) const;

  QString file_;
  QString path_;
  QJsonObject object_;
};

// Formats a number for messages without trailing noise (0.5, 1e+08).
QString formatNumber(double value);

}  // namespace handover::app
