#include "ui/qt/panels.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <initializer_list>

#include "core/common/conventions.hpp"
#include "core/common/resources.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/mesh/builtin_hulls.hpp"

namespace helmwave::gui {

namespace {

QDoubleSpinBox* spinBox(double minimum, double maximum, double value, int decimals, const QString& suffix,
                        double step, const QString& tip) {
  auto* box = new QDoubleSpinBox;
  box->setRange(minimum, maximum);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setValue(value);
  box->setSuffix(suffix);
  box->setToolTip(tip);
  box->setKeyboardTracking(false);  // changed() once per finished edit, not per key stroke
  box->setAlignment(Qt::AlignRight);
  return box;
}

QLabel* statsLabel() {
  auto* label = new QLabel;
  label->setTextFormat(Qt::RichText);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  return label;
}

/// A check box "default" next to a value: checked = use the default, the spin box is disabled.
QWidget* withDefault(QCheckBox* useDefault, QWidget* value) {
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(value, 1);
  layout->addWidget(useDefault);
  QObject::connect(useDefault, &QCheckBox::toggled, value,
                   [value](bool checked) { value->setEnabled(!checked); });
  value->setEnabled(!useDefault->isChecked());
  return row;
}

constexpr const char* kMeshFileItem = "Mesh file...";

}  // namespace

// ---------------------------------------------------------------------------------------------------------
HullPanel::HullPanel(QWidget* parent) : QWidget(parent) {
  source_ = new QComboBox;
  for (const auto& name : mesh::builtinHullNames())
    source_->addItem(QString::fromStdString(name));
  source_->addItem(QString::fromLatin1(kMeshFileItem));
  source_->setToolTip(tr("Built-in hull, or a mesh file (STL, OBJ, PLY, OFF, WAMIT GDF, NEMOH)"));
  parameters_ = new QLineEdit;
  parameters_->setPlaceholderText(tr("e.g. L=3,B=0.3,T=0.1875"));
  parameters_->setToolTip(tr("Parameters of the built-in hull, key=value separated by commas"));
  meshFile_ = new QLineEdit;
  meshFile_->setPlaceholderText(tr("drop a mesh file on the 3D view"));
  browse_ = new QPushButton(tr("Browse..."));
  auto* fileRow = new QWidget;
  auto* fileLayout = new QHBoxLayout(fileRow);
  fileLayout->setContentsMargins(0, 0, 0, 0);
  fileLayout->addWidget(meshFile_, 1);
  fileLayout->addWidget(browse_);

  designDraft_ = new QCheckBox(tr("design"));
  designDraft_->setChecked(true);
  draft_ = spinBox(0.001, 100.0, 9.5, 3, tr(" m"), 0.1, tr("Draught, keel to calm waterline"));
  scale_ = spinBox(1e-4, 1e4, 1.0, 4, QString(), 0.1, tr("Mesh files: factor applied to the coordinates"));
  defaultPanels_ = new QCheckBox(tr("default"));
  defaultPanels_->setChecked(true);
  panels_ = new QSpinBox;
  panels_->setRange(50, 50000);
  panels_->setValue(2000);
  panels_->setSingleStep(100);
  panels_->setAlignment(Qt::AlignRight);
  panels_->setToolTip(tr("Built-in hulls: target number of wetted panels"));
  apply_ = new QPushButton(tr("Load hull"));
  apply_->setDefault(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Hull"), source_);
  form->addRow(tr("Parameters"), parameters_);
  form->addRow(tr("File"), fileRow);
  form->addRow(tr("Draught"), withDefault(designDraft_, draft_));
  form->addRow(tr("Scale"), scale_);
  form->addRow(tr("Panels"), withDefault(defaultPanels_, panels_));
  form->addRow(QString(), apply_);

  auto* statsBox = new QGroupBox(tr("Mesh"));
  meshStats_ = statsLabel();
  (new QVBoxLayout(statsBox))->addWidget(meshStats_);
  auto* hydroBox = new QGroupBox(tr("Hydrostatics"));
  hydrostatics_ = statsLabel();
  (new QVBoxLayout(hydroBox))->addWidget(hydrostatics_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(statsBox);
  layout->addWidget(hydroBox);
  layout->addStretch(1);

  connect(source_, &QComboBox::currentTextChanged, this, [this] { updateEnabled(); });
  connect(apply_, &QPushButton::clicked, this, &HullPanel::applyRequested);
  connect(parameters_, &QLineEdit::returnPressed, this, &HullPanel::applyRequested);
  connect(meshFile_, &QLineEdit::returnPressed, this, &HullPanel::applyRequested);
  connect(browse_, &QPushButton::clicked, this, &HullPanel::browseRequested);
  updateEnabled();
}

void HullPanel::updateEnabled() {
  const bool file = source_->currentText() == QLatin1String(kMeshFileItem);
  parameters_->setEnabled(!file);
  meshFile_->setEnabled(file);
  scale_->setEnabled(file);
  panels_->setEnabled(!file && !defaultPanels_->isChecked());
  defaultPanels_->setEnabled(!file);
}

void HullPanel::read(GuiScenario& scenario) const {
  if (source_->currentText() == QLatin1String(kMeshFileItem)) {
    scenario.hullSpec = meshFile_->text().trimmed().toStdString();
  } else {
    const QString parameters = parameters_->text().trimmed();
    scenario.hullSpec = (parameters.isEmpty() ? source_->currentText()
                                              : source_->currentText() + QLatin1Char(':') + parameters)
                            .toStdString();
  }
  scenario.draft = designDraft_->isChecked() ? std::nullopt : std::optional<double>(draft_->value());
  scenario.meshScale = scale_->value();
  scenario.hullPanels = defaultPanels_->isChecked() ? std::nullopt : std::optional<int>(panels_->value());
}

void HullPanel::write(const GuiScenario& scenario) {
  const QString spec = QString::fromStdString(scenario.hullSpec);
  const QString name = spec.section(QLatin1Char(':'), 0, 0);
  if (source_->findText(name) >= 0 && !spec.contains(QLatin1Char('/')) && !spec.contains(QLatin1Char('.'))) {
    source_->setCurrentText(name);
    parameters_->setText(spec.section(QLatin1Char(':'), 1));
  } else {
    source_->setCurrentText(QLatin1String(kMeshFileItem));
    meshFile_->setText(spec);
  }
  designDraft_->setChecked(!scenario.draft);
  if (scenario.draft)
    draft_->setValue(*scenario.draft);
  scale_->setValue(scenario.meshScale);
  defaultPanels_->setChecked(!scenario.hullPanels);
  if (scenario.hullPanels)
    panels_->setValue(*scenario.hullPanels);
  updateEnabled();
}

void HullPanel::setMeshFile(const QString& path) {
  source_->setCurrentText(QLatin1String(kMeshFileItem));
  meshFile_->setText(path);
  updateEnabled();
}

void HullPanel::showStatistics(const QString& meshHtml, const QString& hydrostaticsHtml) {
  meshStats_->setText(meshHtml);
  hydrostatics_->setText(hydrostaticsHtml);
}

void HullPanel::setLoading(bool loading) {
  apply_->setEnabled(!loading);
  apply_->setText(loading ? tr("Loading...") : tr("Load hull"));
}

// ---------------------------------------------------------------------------------------------------------
ShipPanel::ShipPanel(QWidget* parent) : QWidget(parent) {
  ship_ = new QComboBox;
  ship_->setEditable(true);
  ship_->setInsertPolicy(QComboBox::NoInsert);
  try {
    for (const auto& name : maneuvering::builtInShipNames())
      ship_->addItem(QString::fromStdString(name));
  } catch (const std::exception&) {
    // No ship directory: the user can still type or browse a ship file.
  }
  ship_->setToolTip(tr("MMG ship data: a built-in ship or a ship file (JSON, docs/mmg.md)"));
  browse_ = new QPushButton(tr("Browse..."));
  auto* row = new QWidget;
  auto* rowLayout = new QHBoxLayout(row);
  rowLayout->setContentsMargins(0, 0, 0, 0);
  rowLayout->addWidget(ship_, 1);
  rowLayout->addWidget(browse_);
  auto* form = new QFormLayout;
  form->addRow(tr("Ship data"), row);
  auto* box = new QGroupBox(tr("Particulars and mass properties"));
  properties_ = statsLabel();
  (new QVBoxLayout(box))->addWidget(properties_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(box);
  layout->addStretch(1);
  connect(ship_, QOverload<int>::of(&QComboBox::activated), this, &ShipPanel::shipChanged);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open ship data file"), QString(),
                                                      tr("Ship files (*.json);;All files (*)"));
    if (!file.isEmpty()) {
      ship_->setCurrentText(file);
      emit shipChanged();
    }
  });
}

void ShipPanel::read(GuiScenario& scenario) const {
  scenario.ship = ship_->currentText().trimmed().toStdString();
}
void ShipPanel::write(const GuiScenario& scenario) {
  ship_->setCurrentText(QString::fromStdString(scenario.ship));
}
void ShipPanel::showProperties(const QString& html) {
  properties_->setText(html);
}

// ---------------------------------------------------------------------------------------------------------
WavesPanel::WavesPanel(QWidget* parent) : QWidget(parent) {
  calm_ = new QCheckBox(tr("Calm water"));
  calm_->setChecked(true);
  amplitude_ = spinBox(0.001, 20.0, 1.0, 3, tr(" m"), 0.1, tr("Wave amplitude zeta_a"));
  lengthInput_ = new QComboBox;
  lengthInput_->addItem(tr("Wavelength lambda [m]"));
  lengthInput_->addItem(tr("lambda / Lpp [-]"));
  lengthInput_->addItem(tr("Period T [s]"));
  lengthInput_->setCurrentIndex(1);
  lengthValue_ =
      spinBox(0.01, 5000.0, 1.0, 3, QString(), 0.1, tr("Wave length in the unit chosen on the left"));
  direction_ = spinBox(-360.0, 360.0, 180.0, 1, tr(" deg"), 15.0,
                       tr("chi0: direction the wave travels towards, earth frame, from X towards Y; "
                          "180 deg = head seas for the initial course"));
  derived_ = statsLabel();
  coupling_ = new QComboBox;
  coupling_->addItem(tr("Table (drift table)"));
  coupling_->addItem(tr("Direct (seakeeping solver in the maneuver)"));
  coupling_->setToolTip(
      tr("How the mean wave loads X_W, Y_W, N_W enter the maneuver: interpolated from a drift table "
         "(fast once the table exists), or computed by the seakeeping solver running with the maneuver, "
         "with the ship's drift angle and yaw rate in the wave problem (as helmwave-cli maneuver --coupling "
         "direct; minutes to an hour at the default numerics, see the Numerics dock; docs/coupling.md)"));
  driftTable_ = new QLineEdit;
  driftTable_->setPlaceholderText(tr("made on demand (cached)"));
  driftTable_->setClearButtonEnabled(true);
  driftTable_->setToolTip(
      tr("Drift table CSV (helmwave-drift-table 1, docs/coupling.md), e.g. "
         "resources/ships/s175/drift_table_fn015_lambda1.csv. Empty (the default): the table is made on "
         "demand from the ship file's seakeeping hull, 4 speeds x 7 headings at the run's wave length, and "
         "cached by its inputs, so the next run with the same ship, wave length and numerics reads it at "
         "once (docs/coupling.md, \"Tables made on demand and cached\")."));
  browseDriftTable_ = new QPushButton(tr("Browse..."));
  auto* tableRow = new QWidget;
  auto* tableLayout = new QHBoxLayout(tableRow);
  tableLayout->setContentsMargins(0, 0, 0, 0);
  tableLayout->addWidget(driftTable_, 1);
  tableLayout->addWidget(browseDriftTable_);
  couplingStatus_ = statsLabel();
  auto* lengthRow = new QWidget;
  auto* rowLayout = new QHBoxLayout(lengthRow);
  rowLayout->setContentsMargins(0, 0, 0, 0);
  rowLayout->addWidget(lengthInput_);
  rowLayout->addWidget(lengthValue_, 1);
  auto* form = new QFormLayout;
  form->addRow(calm_);
  form->addRow(tr("Amplitude"), amplitude_);
  form->addRow(tr("Length"), lengthRow);
  form->addRow(tr("Direction chi0"), direction_);
  form->addRow(tr("Coupling"), coupling_);
  form->addRow(tr("Drift table"), tableRow);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(derived_);
  layout->addWidget(couplingStatus_);
  layout->addStretch(1);
  auto update = [this] {
    const bool waves = !calm_->isChecked();
    for (QWidget* input : std::initializer_list<QWidget*>{amplitude_, lengthInput_, lengthValue_, direction_,
                                                          coupling_, driftTable_, browseDriftTable_})
      input->setEnabled(waves);
    // The direct coupling computes the loads itself: no drift table.
    const bool table = coupling_->currentIndex() == 0;
    driftTable_->setEnabled(waves && table);
    browseDriftTable_->setEnabled(waves && table);
    updateDerived();
    emit changed();
  };
  connect(calm_, &QCheckBox::toggled, this, update);
  connect(amplitude_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, update);
  connect(lengthValue_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, update);
  connect(direction_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, update);
  connect(lengthInput_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, update);
  connect(coupling_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, update);
  connect(driftTable_, &QLineEdit::editingFinished, this, update);
  connect(driftTable_, &QLineEdit::textChanged, this, [update](const QString& text) {
    if (text.isEmpty())
      update();  // cleared (the clear button): back to the table made on demand
  });
  connect(browseDriftTable_, &QPushButton::clicked, this, [this, update] {
    const QString start = driftTable_->text().isEmpty()
                              ? QString::fromStdString((resourceDirectory() / "ships").string())
                              : QFileInfo(driftTable_->text()).absolutePath();
    const QString file = QFileDialog::getOpenFileName(this, tr("Drift table"), start,
                                                      tr("Drift tables (*.csv);;All files (*)"));
    if (file.isEmpty())
      return;
    driftTable_->setText(file);
    update();
  });
  update();
}

void WavesPanel::showCouplingStatus(const QString& html) {
  couplingStatus_->setText(html);
}

QString WavesPanel::couplingStatus() const {
  return couplingStatus_->text();
}

void WavesPanel::setShipLength(double lpp) {
  lpp_ = lpp;
  updateDerived();
}

void WavesPanel::updateDerived() {
  if (calm_->isChecked()) {
    derived_->setText(tr("<i>Calm water: no wave loads, the MMG model alone.</i>"));
    return;
  }
  // Deep water dispersion omega^2 = g k (conventions.hpp, method.md section 1).
  double lambda = 0.0;
  switch (lengthInput_->currentIndex()) {
    case 0:
      lambda = lengthValue_->value();
      break;
    case 1:
      lambda = lengthValue_->value() * lpp_;
      break;
    default: {
      const double period = lengthValue_->value();
      lambda = kGravity * period * period / (2.0 * kPi);
    }
  }
  if (lambda <= 0.0) {
    derived_->setText(tr("<i>Load a ship to relate lambda/L to a wavelength.</i>"));
    return;
  }
  const double k = 2.0 * kPi / lambda;
  const double omega = std::sqrt(kGravity * k);
  QString text = tr("lambda = %1 m, T = %2 s, omega = %3 rad/s, steepness H/lambda = %4")
                     .arg(lambda, 0, 'f', 1)
                     .arg(2.0 * kPi / omega, 0, 'f', 2)
                     .arg(omega, 0, 'f', 3)
                     .arg(2.0 * amplitude_->value() / lambda, 0, 'f', 4);
  if (lpp_ > 0.0)
    text += tr(", lambda/L = %1").arg(lambda / lpp_, 0, 'f', 2);
  derived_->setText(text);
}

void WavesPanel::read(GuiScenario& scenario) const {
  scenario.calmWater = calm_->isChecked();
  scenario.waveAmplitude = amplitude_->value();
  scenario.waveLengthInput = static_cast<WaveLengthInput>(lengthInput_->currentIndex());
  scenario.waveLengthValue = lengthValue_->value();
  scenario.waveDirectionDeg = direction_->value();
  scenario.waveCoupling = coupling_->currentIndex() == 1 ? WaveCoupling::Direct : WaveCoupling::Table;
  scenario.driftTable = driftTable_->text().trimmed().toStdString();
}

void WavesPanel::write(const GuiScenario& scenario) {
  calm_->setChecked(scenario.calmWater);
  amplitude_->setValue(scenario.waveAmplitude);
  lengthInput_->setCurrentIndex(static_cast<int>(scenario.waveLengthInput));
  lengthValue_->setValue(scenario.waveLengthValue);
  direction_->setValue(scenario.waveDirectionDeg);
  coupling_->setCurrentIndex(scenario.waveCoupling == WaveCoupling::Direct ? 1 : 0);
  driftTable_->setText(QString::fromStdString(scenario.driftTable));
}

// ---------------------------------------------------------------------------------------------------------
ManeuverPanel::ManeuverPanel(QWidget* parent) : QWidget(parent) {
  kind_ = new QComboBox;
  kind_->addItem(tr("Turning circle"));
  kind_->addItem(tr("Zig-zag"));
  side_ = new QComboBox;
  side_->addItem(tr("Starboard"));
  side_->addItem(tr("Port"));
  side_->setToolTip(tr("Turning side, or the side of the first rudder order of a zig-zag"));
  rudder_ = spinBox(0.0, 90.0, 35.0, 1, tr(" deg"), 5.0, tr("Turning: rudder angle |delta|"));
  zigzagA_ = spinBox(0.1, 90.0, 10.0, 1, tr(" deg"), 5.0, tr("Zig-zag A: rudder angle"));
  zigzagB_ =
      spinBox(0.1, 90.0, 10.0, 1, tr(" deg"), 5.0, tr("Zig-zag B: heading change that reverses the rudder"));
  shipRate_ = new QCheckBox(tr("ship"));
  shipRate_->setChecked(true);
  rate_ = spinBox(0.01, 100.0, 2.32, 2, tr(" deg/s"), 0.5, tr("Steering gear rate limit"));
  shipSpeed_ = new QCheckBox(tr("ship"));
  shipSpeed_->setChecked(true);
  speed_ = spinBox(0.01, 30.0, 7.0, 3, tr(" m/s"), 0.1, tr("Approach speed U0"));
  autoRps_ = new QCheckBox(tr("self-prop."));
  autoRps_->setChecked(true);
  rps_ = spinBox(0.01, 100.0, 1.5, 3, tr(" 1/s"), 0.1,
                 tr("Propeller revolutions (constant during the maneuver)"));
  autoDuration_ = new QCheckBox(tr("auto"));
  autoDuration_->setChecked(true);
  duration_ = spinBox(1.0, 1e5, 1000.0, 0, tr(" s"), 50.0, tr("Simulated time"));

  auto* zigzagRow = new QWidget;
  auto* zigzagLayout = new QHBoxLayout(zigzagRow);
  zigzagLayout->setContentsMargins(0, 0, 0, 0);
  zigzagLayout->addWidget(zigzagA_);
  zigzagLayout->addWidget(new QLabel(QStringLiteral("/")));
  zigzagLayout->addWidget(zigzagB_);

  auto* form = new QFormLayout(this);
  form->addRow(tr("Maneuver"), kind_);
  form->addRow(tr("Side"), side_);
  form->addRow(tr("Rudder angle"), rudder_);
  form->addRow(tr("Zig-zag A / B"), zigzagRow);
  form->addRow(tr("Rudder rate"), withDefault(shipRate_, rate_));
  form->addRow(tr("Approach speed"), withDefault(shipSpeed_, speed_));
  form->addRow(tr("Propeller"), withDefault(autoRps_, rps_));
  form->addRow(tr("Duration"), withDefault(autoDuration_, duration_));

  auto emitChanged = [this] {
    updateEnabled();
    emit changed();
  };
  connect(kind_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, emitChanged);
  connect(side_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, emitChanged);
  for (auto* box : {rudder_, zigzagA_, zigzagB_, rate_, speed_, rps_, duration_})
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, emitChanged);
  for (auto* check : {shipRate_, shipSpeed_, autoRps_, autoDuration_})
    connect(check, &QCheckBox::toggled, this, emitChanged);
  updateEnabled();
}

void ManeuverPanel::updateEnabled() {
  const bool zigzag = kind_->currentIndex() == 1;
  rudder_->setEnabled(!zigzag);
  zigzagA_->setEnabled(zigzag);
  zigzagB_->setEnabled(zigzag);
}

void ManeuverPanel::read(GuiScenario& scenario) const {
  scenario.zigzag = kind_->currentIndex() == 1;
  scenario.starboard = side_->currentIndex() == 0;
  scenario.rudderAngleDeg = rudder_->value();
  scenario.zigzagRudderDeg = zigzagA_->value();
  scenario.zigzagHeadingDeg = zigzagB_->value();
  scenario.rudderRateDegPerSecond =
      shipRate_->isChecked() ? std::nullopt : std::optional<double>(rate_->value());
  scenario.approachSpeed = shipSpeed_->isChecked() ? std::nullopt : std::optional<double>(speed_->value());
  scenario.rps = autoRps_->isChecked() ? std::nullopt : std::optional<double>(rps_->value());
  scenario.duration = autoDuration_->isChecked() ? std::nullopt : std::optional<double>(duration_->value());
}

void ManeuverPanel::write(const GuiScenario& scenario) {
  kind_->setCurrentIndex(scenario.zigzag ? 1 : 0);
  side_->setCurrentIndex(scenario.starboard ? 0 : 1);
  rudder_->setValue(scenario.rudderAngleDeg);
  zigzagA_->setValue(scenario.zigzagRudderDeg);
  zigzagB_->setValue(scenario.zigzagHeadingDeg);
  shipRate_->setChecked(!scenario.rudderRateDegPerSecond);
  if (scenario.rudderRateDegPerSecond)
    rate_->setValue(*scenario.rudderRateDegPerSecond);
  shipSpeed_->setChecked(!scenario.approachSpeed);
  if (scenario.approachSpeed)
    speed_->setValue(*scenario.approachSpeed);
  autoRps_->setChecked(!scenario.rps);
  if (scenario.rps)
    rps_->setValue(*scenario.rps);
  autoDuration_->setChecked(!scenario.duration);
  if (scenario.duration)
    duration_->setValue(*scenario.duration);
  updateEnabled();
}

// ---------------------------------------------------------------------------------------------------------
NumericsPanel::NumericsPanel(QWidget* parent) : QWidget(parent) {
  const GuiScenario defaults;
  stepFactor_ =
      spinBox(0.0005, 0.2, defaults.timeStepFactor, 4, tr(" L/U0"), 0.005,
              tr("MMG RK4 time step as a fraction of L/U0 (0.01: indices change < 0.05 % when halved, "
                 "tests/maneuvering)"));
  // The wave problem's numerics: 0 (the minimum) shows "automatic" and leaves the field empty, so that the
  // run uses the validated defaults (docs/seakeeping-convergence.md).
  hullPanels_ = new QSpinBox;
  hullPanels_->setRange(0, 20000);
  hullPanels_->setSingleStep(100);
  hullPanels_->setSpecialValueText(tr("automatic"));
  hullPanels_->setToolTip(
      tr("Wave problem: target wetted panels of the ship's seakeeping hull "
         "(automatic: the built-in hull's default, 2000 for the S-175)"));
  panelsPerWavelength_ = new QDoubleSpinBox;
  panelsPerWavelength_->setRange(0.0, 100.0);
  panelsPerWavelength_->setDecimals(1);
  panelsPerWavelength_->setSpecialValueText(tr("automatic"));
  panelsPerWavelength_->setToolTip(
      tr("Wave problem: free-surface panels per resolved wave length (automatic: 8 at forward speed)"));
  stepsPerPeriod_ = new QSpinBox;
  stepsPerPeriod_->setRange(0, 5000);
  stepsPerPeriod_->setSpecialValueText(tr("automatic"));
  stepsPerPeriod_->setToolTip(
      tr("Wave problem: time steps per encounter period (automatic: half the "
         "stability limit)"));
  write(defaults);
  auto* restore = new QPushButton(tr("Restore defaults"));
  auto* form = new QFormLayout(this);
  form->addRow(tr("MMG time step"), stepFactor_);
  form->addRow(tr("Wave problem hull panels"), hullPanels_);
  form->addRow(tr("FS panels / lambda"), panelsPerWavelength_);
  form->addRow(tr("Steps / period"), stepsPerPeriod_);
  form->addRow(QString(), restore);
  auto* note =
      new QLabel(tr("<i>The wave-problem settings apply to direct coupling and to drift tables made "
                    "on demand; a given table file keeps its own.</i>"));
  note->setWordWrap(true);
  form->addRow(note);
  connect(restore, &QPushButton::clicked, this, [this] {
    GuiScenario fresh;
    write(fresh);
    emit changed();
  });
  connect(stepFactor_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &NumericsPanel::changed);
  connect(hullPanels_, QOverload<int>::of(&QSpinBox::valueChanged), this, &NumericsPanel::changed);
  connect(panelsPerWavelength_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &NumericsPanel::changed);
  connect(stepsPerPeriod_, QOverload<int>::of(&QSpinBox::valueChanged), this, &NumericsPanel::changed);
}

void NumericsPanel::read(GuiScenario& scenario) const {
  scenario.timeStepFactor = stepFactor_->value();
  scenario::WaveProblemFields& fields = scenario.waveProblem;
  fields.panels = hullPanels_->value() > 0 ? std::optional<int>(hullPanels_->value()) : std::nullopt;
  fields.fsPanelsPerWavelength = panelsPerWavelength_->value() > 0.0
                                     ? std::optional<double>(panelsPerWavelength_->value())
                                     : std::nullopt;
  fields.stepsPerPeriod =
      stepsPerPeriod_->value() > 0 ? std::optional<int>(stepsPerPeriod_->value()) : std::nullopt;
}

void NumericsPanel::write(const GuiScenario& scenario) {
  stepFactor_->setValue(scenario.timeStepFactor);
  const scenario::WaveProblemFields& fields = scenario.waveProblem;
  hullPanels_->setValue(fields.panels.value_or(0));
  panelsPerWavelength_->setValue(fields.fsPanelsPerWavelength.value_or(0.0));
  stepsPerPeriod_->setValue(fields.stepsPerPeriod.value_or(0));
}

}  // namespace helmwave::gui
