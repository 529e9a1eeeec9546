// ThresholdStrip and ParameterPanel: editors from the schema, messages, the set files.
#include "ui/panels/parameter_panel.hpp"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>
#include <map>

namespace handover::ui {
namespace {

QLabel* makeMessageLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setStyleSheet(QStringLiteral("color: #b01c1c;"));
  label->setVisible(false);
  return label;
}

void showMessage(QLabel* label, const QString& text, bool error) {
  label->setStyleSheet(error ? QStringLiteral("color: #b01c1c;")
                             : QStringLiteral("color: #205020;"));
  label->setText(text);
  label->setVisible(!text.isEmpty());
}

QString groupTitle(const std::string& group) {
  static const std::map<std::string, QString> titles{
      {"contact", QStringLiteral("Contact model (docs/method.md §1)")},
      {"observer", QStringLiteral("Slip observer (Eqs. 9–11)")},
      {"grip", QStringLiteral("Grip control (Eqs. 12–13)")},
      {"loop", QStringLiteral("Loop")},
      {"servo", QStringLiteral("Visual servo (Eqs. 1–7)")},
      {"fsm", QStringLiteral("State machines (Eqs. 14–20)")},
      {"motion", QStringLiteral("Arm motions and timers")},
      {"sensor", QStringLiteral("Sensing")},
  };
  const auto it = titles.find(group);
  return it != titles.end() ? it->second : QString::fromStdString(group);
}

}  // namespace

const std::vector<std::string>& ThresholdStrip::keys() {
  static const std::vector<std::string> keys{
      "fsm.lift_threshold",          "fsm.pull_threshold", "fsm.virtual_angle_threshold",
      "fsm.slip_velocity_threshold", "fsm.share_ratio",    "fsm.withdraw_ratio"};
  return keys;
}

ThresholdStrip::ThresholdStrip(ParameterSet& parameters, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  layout->setSpacing(2);
  for (const std::string& key : keys()) {
    const app::ParameterSpec* spec = parameters.schema().find(key);
    if (spec == nullptr) continue;
    auto* editor = new ParameterEditor(parameters, *spec, true, this);
    editors_.push_back(editor);
    layout->addWidget(editor);
    connect(editor, &ParameterEditor::refused, this, [this](const QString& text) {
      message_->setText(text);
      message_->setVisible(true);
    });
    connect(editor, &ParameterEditor::applied, this, [this] { message_->setVisible(false); });
  }
  message_ = makeMessageLabel(this);
  layout->addWidget(message_);
  layout->addStretch(1);
  connect(&parameters, &ParameterSet::changed, this, [this] {
    for (ParameterEditor* e : editors_) e->sync();
  });
  connect(&parameters, &ParameterSet::lockChanged, this, [this] {
    for (ParameterEditor* e : editors_) e->sync();
  });
}

ParameterEditor* ThresholdStrip::editor(const std::string& key) const {
  for (ParameterEditor* e : editors_) {
    if (e->key() == key) return e;
  }
  return nullptr;
}

QString ThresholdStrip::message() const {
  return message_->isVisible() ? message_->text() : QString();
}

ParameterPanel::ParameterPanel(ParameterSet& parameters, QWidget* parent)
    : QWidget(parent), parameters_(parameters) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  auto* bar = new QHBoxLayout;
  version_ = new QLabel(this);
  version_->setToolTip(QStringLiteral(
      "The worker adopts a parameter snapshot at a tick boundary and echoes its version; "
      "\"sent\" is the newest snapshot this window published"));
  bar->addWidget(version_, 1);
  const auto addButton = [&](const QString& text, const QString& tip, auto slot) {
    auto* button = new QPushButton(text, this);
    button->setToolTip(tip);
    connect(button, &QPushButton::clicked, this, slot);
    bar->addWidget(button);
    return button;
  };
  addButton(QStringLiteral("Save…"), QStringLiteral("Save every parameter to a JSON file"),
            &ParameterPanel::save);
  addButton(QStringLiteral("Load…"),
            QStringLiteral("Load a parameter set saved before (validated; all or nothing)"),
            &ParameterPanel::load);
  addButton(QStringLiteral("Compare…"),
            QStringLiteral("List the differences between the current values and a saved set"),
            &ParameterPanel::compare);
  addButton(QStringLiteral("Defaults"), QStringLiteral("Reset every parameter to its default"),
            [this] {
              if (auto refusal = parameters_.resetAllToDefaults()) {
                setMessage(*refusal, true);
              } else {
                setMessage(QStringLiteral("every parameter at its default"), false);
              }
            });
  outer->addLayout(bar);
  message_ = makeMessageLabel(this);
  outer->addWidget(message_);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scroll);
  auto* grid = new QGridLayout(content);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(8);
  std::vector<std::string> groups;
  for (const app::ParameterSpec& spec : parameters_.schema().parameters()) {
    if (std::find(groups.begin(), groups.end(), spec.group) == groups.end()) {
      groups.push_back(spec.group);
    }
  }
  constexpr int kColumns = 4;
  int index = 0;
  for (const std::string& group : groups) {
    auto* box = new QGroupBox(groupTitle(group), content);
    auto* rows = new QVBoxLayout(box);
    rows->setSpacing(1);
    rows->setContentsMargins(6, 4, 6, 4);
    for (const app::ParameterSpec& spec : parameters_.schema().parameters()) {
      if (spec.group != group) continue;
      auto* editor = new ParameterEditor(parameters_, spec, false, box);
      editors_.push_back(editor);
      rows->addWidget(editor);
      connect(editor, &ParameterEditor::refused, this,
              [this](const QString& text) { setMessage(text, true); });
      connect(editor, &ParameterEditor::applied, this, [this] { setMessage({}, false); });
    }
    rows->addStretch(1);
    grid->addWidget(box, index / kColumns, index % kColumns);
    ++index;
  }
  grid->setRowStretch(grid->rowCount(), 1);
  scroll->setWidget(content);
  outer->addWidget(scroll, 1);

  connect(&parameters_, &ParameterSet::changed, this, [this] {
    for (ParameterEditor* e : editors_) e->sync();
  });
  connect(&parameters_, &ParameterSet::lockChanged, this, [this] {
    for (ParameterEditor* e : editors_) e->sync();
  });
  setVersions(0, 0, false);
}

ParameterEditor* ParameterPanel::editor(const std::string& key) const {
  for (ParameterEditor* e : editors_) {
    if (e->key() == key) return e;
  }
  return nullptr;
}

QString ParameterPanel::message() const {
  return message_->isVisible() ? message_->text() : QString();
}

void ParameterPanel::setMessage(const QString& text, bool error) {
  showMessage(message_, text, error);
}

void ParameterPanel::setVersions(std::uint32_t sent, std::uint32_t adopted, bool running) {
  version_->setText(running ? QStringLiteral("parameters: worker runs v%1 (sent v%2)%3")
                                  .arg(adopted)
                                  .arg(sent)
                                  .arg(adopted == sent ? QString() : QStringLiteral(" …"))
                            : QStringLiteral("parameters: no run (changes apply to the next one)"));
}

QString ParameterPanel::versionText() const {
  return version_->text();
}

void ParameterPanel::save() {
  const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save parameter set"),
                                                    QStringLiteral("parameters.json"),
                                                    QStringLiteral("Parameter sets (*.json)"));
  if (!path.isEmpty()) saveTo(path);
}

void ParameterPanel::load() {
  const QString path =
      QFileDialog::getOpenFileName(this, QStringLiteral("Load parameter set"), QString(),
                                   QStringLiteral("Parameter sets (*.json)"));
  if (!path.isEmpty()) loadFrom(path);
}

void ParameterPanel::compare() {
  const QString path =
      QFileDialog::getOpenFileName(this, QStringLiteral("Compare with parameter set"), QString(),
                                   QStringLiteral("Parameter sets (*.json)"));
  if (!path.isEmpty()) compareWith(path);
}

void ParameterPanel::saveTo(const QString& path) {
  try {
    parameters_.save(path);
    setMessage(QStringLiteral("saved to %1").arg(path), false);
  } catch (const std::exception& error) {
    setMessage(QString::fromUtf8(error.what()), true);
  }
}

void ParameterPanel::loadFrom(const QString& path) {
  if (const std::optional<QString> refusal = parameters_.load(path)) {
    setMessage(*refusal, true);
  } else {
    setMessage(QStringLiteral("loaded %1").arg(QFileInfo(path).fileName()), false);
  }
}

void ParameterPanel::compareWith(const QString& path) {
  core::ControlParameters other;
  try {
    other = parameters_.read(path, parameters_.values());
  } catch (const std::exception& error) {
    setMessage(QString::fromUtf8(error.what()), true);
    return;
  }
  const auto differences = parameters_.differences(parameters_.values(), other);
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("compareDialog"));
  dialog->setWindowTitle(
      QStringLiteral("Parameters: current vs %1").arg(QFileInfo(path).fileName()));
  auto* layout = new QVBoxLayout(dialog);
  auto* table = new QTableWidget(static_cast<int>(differences.size()), 4, dialog);
  table->setObjectName(QStringLiteral("differences"));
  table->setHorizontalHeaderLabels({QStringLiteral("parameter"), QStringLiteral("current"),
                                    QStringLiteral("file"), QStringLiteral("unit")});
  for (int row = 0; row < static_cast<int>(differences.size()); ++row) {
    const ParameterDifference& d = differences[static_cast<std::size_t>(row)];
    const app::ParameterSpec* spec = parameters_.schema().find(d.key);
    table->setItem(row, 0,
                   new QTableWidgetItem(QStringLiteral("%1  (%2)")
                                            .arg(QString::fromStdString(spec->symbol),
                                                 QString::fromStdString(d.key))));
    table->setItem(row, 1, new QTableWidgetItem(QString::number(d.before, 'g', 6)));
    table->setItem(row, 2, new QTableWidgetItem(QString::number(d.after, 'g', 6)));
    table->setItem(row, 3, new QTableWidgetItem(QString::fromStdString(spec->unit)));
  }
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(new QLabel(
      differences.empty() ? QStringLiteral("The two sets are identical.")
                          : QStringLiteral("%1 parameters differ.").arg(differences.size()),
      dialog));
  layout->addWidget(table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  auto* apply =
      buttons->addButton(QStringLiteral("Load the file's values"), QDialogButtonBox::AcceptRole);
  apply->setEnabled(!differences.empty());
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  connect(apply, &QPushButton::clicked, dialog, [this, dialog, path] {
    loadFrom(path);
    dialog->accept();
  });
  layout->addWidget(buttons);
  dialog->resize(560, 360);
  dialog->show();
  setMessage(QStringLiteral("%1 parameters differ from %2")
                 .arg(differences.size())
                 .arg(QFileInfo(path).fileName()),
             false);
}

}  // namespace handover::ui
