#include "ui/qt/run_builder.hpp"

#include <QString>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/scenario/wave_loads.hpp"

namespace helmwave::gui {

maneuvering::ManeuverSettings makeManeuverSettings(const GuiScenario& scenario,
                                                   const maneuvering::MmgShip& ship) {
  maneuvering::ManeuverSettings settings;
  settings.kind = scenario.zigzag ? maneuvering::ManeuverKind::ZigZag : maneuvering::ManeuverKind::Turning;
  settings.side = scenario.starboard ? maneuvering::TurnSide::Starboard : maneuvering::TurnSide::Port;
  settings.rudderAngle =
      degreesToRadians(scenario.zigzag ? scenario.zigzagRudderDeg : scenario.rudderAngleDeg);
  settings.zigzagHeading = scenario.zigzag ? degreesToRadians(scenario.zigzagHeadingDeg) : 0.0;
  settings.approachSpeed = scenario.approachSpeed.value_or(ship.approachSpeed);
  settings.rps = scenario.rps;
  if (scenario.rudderRateDegPerSecond)
    settings.rudderRate = degreesToRadians(*scenario.rudderRateDegPerSecond);
  settings.duration = scenario.duration;
  if (settings.approachSpeed > 0.0 && ship.lpp > 0.0)
    settings.timeStep = scenario.timeStepFactor * ship.lpp / settings.approachSpeed;
  maneuvering::validateManeuver(ship, settings);
  return settings;
}

double waveLength(const GuiScenario& scenario, double lpp) {
  switch (scenario.waveLengthInput) {
    case WaveLengthInput::Wavelength:
      return scenario.waveLengthValue;
    case WaveLengthInput::LambdaOverL:
      return scenario.waveLengthValue * lpp;
    case WaveLengthInput::Period:
      return kGravity * scenario.waveLengthValue * scenario.waveLengthValue / (2.0 * kPi);
  }
  return 0.0;
}

scenario::WaveFields waveFields(const GuiScenario& scenario) {
  scenario::WaveFields fields;
  fields.calm = scenario.calmWater;
  fields.amplitudeM = scenario.waveAmplitude;
  fields.directionDeg = scenario.waveDirectionDeg;
  switch (scenario.waveLengthInput) {
    case WaveLengthInput::Wavelength:
      fields.lengthKey = scenario::WaveLengthKey::Wavelength;
      break;
    case WaveLengthInput::LambdaOverL:
      fields.lengthKey = scenario::WaveLengthKey::LambdaOverL;
      break;
    case WaveLengthInput::Period:
      fields.lengthKey = scenario::WaveLengthKey::Period;
      break;
  }
  fields.lengthValue = scenario.waveLengthValue;
  return fields;
}

scenario::CouplingFields couplingFields(const GuiScenario& scenario) {
  scenario::CouplingFields fields;
  fields.mode = scenario.waveCoupling == WaveCoupling::Direct ? "direct" : "table";
  if (!scenario.driftTable.empty())
    fields.driftTable = scenario.driftTable;
  return fields;
}

std::optional<std::string> calmWaterReason(const GuiScenario& scenario, const maneuvering::MmgShip& ship) {
  if (scenario.calmWater)
    return std::nullopt;
  if (!ship.seakeeping || ship.seakeeping->hull.empty())
    return "ship '" + ship.name +
           "' has no hull mesh linked (its ship file has no \"seakeeping\" section), so no drift table "
           "exists for it: the run is the calm-water maneuver; the wave field is drawn for orientation only";
  if (scenario.waveCoupling == WaveCoupling::Table && scenario.driftTable.empty())
    return "no drift table chosen (Waves dock, \"Drift table\"): the run is the calm-water maneuver; the "
           "wave field is drawn for orientation only";
  return std::nullopt;
}

namespace {

/// A field of the slow state and the time-series column that records it. Both are in Helmwave's frames
/// already (the integrator converts in core/maneuvering/mmg_frame.hpp), so the preview copies, never
/// converts.
struct PreviewColumn {
  double maneuvering::BodyFrameState::*state;
  std::vector<double> maneuvering::ManeuverTimeSeries::*series;
};

/// Every column of the live preview except time (the propeller and the wave loads are not previewed).
constexpr PreviewColumn kPreviewColumns[] = {
    {&maneuvering::BodyFrameState::x, &maneuvering::ManeuverTimeSeries::x},
    {&maneuvering::BodyFrameState::y, &maneuvering::ManeuverTimeSeries::y},
    {&maneuvering::BodyFrameState::psi, &maneuvering::ManeuverTimeSeries::psi},
    {&maneuvering::BodyFrameState::u, &maneuvering::ManeuverTimeSeries::u},
    {&maneuvering::BodyFrameState::v, &maneuvering::ManeuverTimeSeries::v},
    {&maneuvering::BodyFrameState::r, &maneuvering::ManeuverTimeSeries::r},
    {&maneuvering::BodyFrameState::rudderAngle, &maneuvering::ManeuverTimeSeries::rudderAngle},
};

/// Collects the integrator's accepted samples (ManeuverSettings::onAcceptedStep: once each, in time order)
/// for the live preview, thinned to one per minimumSpacing seconds.
class PreviewRecorder {
 public:
  PreviewRecorder(maneuvering::ManeuverResult header, double minimumSpacing,
                  const PartialResultCallback& partial)
      : preview_(std::move(header)), spacing_(minimumSpacing), partial_(partial) {}

  void record(const maneuvering::BodyFrameState& state) {
    auto& s = preview_.series;
    if (!s.time.empty() && state.time < s.time.back() + spacing_)
      return;
    s.time.push_back(state.time);
    for (const PreviewColumn& column : kPreviewColumns)
      (s.*column.series).push_back(state.*column.state);
    if (partial_)
      partial_(preview_);  // the worker throttles what it forwards
  }

 private:
  maneuvering::ManeuverResult preview_;
  double spacing_;
  const PartialResultCallback& partial_;
};

}  // namespace

std::shared_ptr<const SimulationJob> makeManeuverJob(const GuiScenario& scenario) {
  auto job = std::make_shared<SimulationJob>();
  job->title = QStringLiteral("%1 %2 of %3")
                   .arg(scenario.zigzag ? QStringLiteral("%1/%2 zig-zag")
                                              .arg(scenario.zigzagRudderDeg)
                                              .arg(scenario.zigzagHeadingDeg)
                                        : QStringLiteral("%1 deg turning").arg(scenario.rudderAngleDeg))
                   .arg(scenario.starboard ? QStringLiteral("to starboard") : QStringLiteral("to port"))
                   .arg(QString::fromStdString(scenario.ship));
  job->warnings = std::make_shared<RunWarnings>();
  const GuiScenario snapshot = scenario;  // the worker computes from this copy only
  job->compute = [snapshot, warnings = job->warnings](ProgressSink& progress,
                                                      const PartialResultCallback& partial) {
    progress.report(0.0, "reading ship data");
    const maneuvering::MmgShip ship = maneuvering::loadShip(snapshot.ship);
    maneuvering::ManeuverSettings settings = makeManeuverSettings(snapshot, ship);
    // In waves: the CLI's wave and table-coupled loads (alive until simulateManeuver returns).
    std::optional<scenario::WaveLoadModel> waves;
    if (!snapshot.calmWater && !calmWaterReason(snapshot, ship)) {
      progress.report(0.0, "reading the drift table");
      waves = scenario::makeWaveLoadModel(waveFields(snapshot), couplingFields(snapshot), ship,
                                          [warnings](const std::string& text) { warnings->add(text); });
      if (waves)
        waves->attachTo(settings);
    }
    const maneuvering::MmgModel model(ship);

    maneuvering::ManeuverResult header;
    header.shipName = ship.name;
    header.lpp = ship.lpp;
    header.beam = ship.beam;
    header.approachSpeed = settings.approachSpeed;
    header.maneuverKind = snapshot.zigzag ? "zigzag" : "turning";
    // One preview point per 2 % of L/U0 keeps the copies the worker makes small.
    const double spacing = 0.02 * ship.lpp / std::max(settings.approachSpeed, 1e-6);
    PreviewRecorder recorder(header, spacing, partial);
    settings.onAcceptedStep = [&recorder](const maneuvering::BodyFrameState& state) {
      recorder.record(state);
    };
    maneuvering::ManeuverResult result = maneuvering::simulateManeuver(model, settings, &progress);
    if (waves)
      coupling::fillWaveColumns(waves->wave, result.series);
    return result;
  };
  return job;
}

}  // namespace helmwave::gui
