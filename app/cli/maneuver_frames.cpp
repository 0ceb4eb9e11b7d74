/// helmwave-cli maneuver --frames DIR (--frame-interval, --frame-size) and the capture of the direct
/// coupling's disturbance elevation for wavefield.png and the frames.
#include "app/cli/maneuver_frames.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>

#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

#ifdef HELMWAVE_HAVE_RENDER
#include "ui/render/disturbance_history.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/maneuver_figures.hpp"
#include "ui/render/maneuver_frames.hpp"
#include "ui/render/offscreen_window.hpp"
#endif

namespace helmwave::cli {

void addFrameFlags(CLI::App& command, FrameFlags& flags) {
  command.add_option("--frames", flags.directory,
                     "render a PNG frame sequence of the ship in its wave field along the track to DIR "
                     "(frame_00000.png, ... and frames.csv; camera following the ship, one colour range; "
                     "with --coupling direct the total wave, incident plus disturbance)");
  command.add_option("--frame-interval", flags.interval,
                     "time between frames [s] (default 0.4 Lpp/U0, 20 default maneuvering steps: 11.3 s and "
                     "about 110 frames for the S-175 35 deg turning at Fn 0.15)");
  command.add_option("--frame-size", flags.size,
                     std::string("frame size WxH [px] (default ") + kDefaultFrameSize + ")");
}

#ifdef HELMWAVE_HAVE_RENDER

namespace {

/// Disturbance statistics of frames.csv: near = within this many ship lengths of the waterline, outer =
/// beyond this fraction of the grid's extent (inside the damping beach for the usual beach widths).
constexpr double kNearLengths = 0.1;
/// Default frame interval in L/U0: 20 steps of the MMG default RK4 step 0.02 L/U0.
constexpr double kDefaultIntervalFactor = 0.4;
constexpr double kOuterFraction = 0.75;
/// The wavefield.png fallback (the turn never reaches 180 deg): at most this many snapshots spread over the
/// run, thinned by half whenever full, the one nearest the middle used.
constexpr std::size_t kMiddleCandidates = 16;

}  // namespace

/// What is captured during the run (direct coupling only).
struct ManeuverFrames::Capture {
  const coupling::DirectWaveLoads* direct = nullptr;
  std::shared_ptr<const mesh::PanelMesh> grid;
  Eigen::VectorXd distanceFromWaterline;
  std::optional<render::FrameSchedule> schedule;
  std::vector<render::DisturbanceSnapshot> frames;
  bool waveField = false;
  std::optional<render::DisturbanceSnapshot> halfTurn;
  std::vector<render::DisturbanceSnapshot> middleCandidates;
  double candidateSpacing = 0.0;
  double nextCandidate = 0.0;
  bool started = false;
  double previousPsi = 0.0;
  double headingChange = 0.0;

  render::DisturbanceSnapshot snapshot(const maneuvering::BodyFrameState& state) const {
    return render::captureDisturbance(*direct, state);
  }

  void onSample(const maneuvering::BodyFrameState& state) {
    if (started)
      headingChange += shortestAngleStep(previousPsi, state.psi);
    started = true;
    previousPsi = state.psi;
    if (schedule && schedule->due(state.time)) {
      frames.push_back(snapshot(state));
    }
    if (!waveField || halfTurn) {
      return;
    }
    // The instant of wavefield.png (render::waveFieldInstant): the first sample with 180 deg of heading
    // change, else the middle of the run, which is known only at its end.
    if (std::abs(headingChange) >= kPi) {
      halfTurn = snapshot(state);
      middleCandidates.clear();
      return;
    }
    if (state.time >= nextCandidate) {
      middleCandidates.push_back(snapshot(state));
      if (middleCandidates.size() == kMiddleCandidates) {
        std::vector<render::DisturbanceSnapshot> kept;
        for (std::size_t index = 0; index < middleCandidates.size(); index += 2)
          kept.push_back(std::move(middleCandidates[index]));
        middleCandidates = std::move(kept);
        candidateSpacing *= 2.0;
      }
      nextCandidate = middleCandidates.back().time + candidateSpacing;
    }
  }
};

ManeuverFrames::ManeuverFrames(const FrameFlags& flags, bool figures, double lpp, double approachSpeed,
                               const coupling::DirectWaveLoads* direct)
    : flags_(flags) {
  const double timeScale = lpp / approachSpeed;
  interval_ = flags.interval.value_or(kDefaultIntervalFactor * timeScale);
  if (!requested()) {
    if (flags.interval)
      throw InputError("--frame-interval applies to --frames DIR");
    if (flags.size)
      throw InputError("--frame-size applies to --frames DIR");
  } else {
    if (!(interval_ > 0.0) || !std::isfinite(interval_))
      throw InputError("--frame-interval must be > 0 s, got " + std::to_string(interval_));
    render::validateImageSize(render::parseImageSize(flags.size.value_or(kDefaultFrameSize)));
    render::createFigureDirectory(*flags.directory);  // a bad path fails now, not after the run
  }
  if (!direct || (!requested() && !figures))
    return;
  capture_ = std::make_unique<Capture>();
  capture_->direct = direct;
  capture_->grid = render::disturbanceGrid(*direct);
  capture_->distanceFromWaterline = direct->stepper().freeSurfaceGrid().distanceFromWaterline();
  if (requested())
    capture_->schedule.emplace(interval_);
  capture_->waveField = figures;
  capture_->candidateSpacing = 0.5 * timeScale;
}

ManeuverFrames::~ManeuverFrames() = default;

void ManeuverFrames::attach(maneuvering::ManeuverSettings& settings) {
  if (!capture_)
    return;
  maneuvering::AcceptedStepFunction first = settings.onAcceptedStep;
  Capture* capture = capture_.get();
  settings.onAcceptedStep = [first, capture](const maneuvering::BodyFrameState& state) {
    if (first)
      first(state);  // the direct coupling advances the wave problem to this sample first
    capture->onSample(state);
  };
}

void ManeuverFrames::addTo(render::ManeuverFigureOptions& figures,
                           const maneuvering::ManeuverResult& result) const {
  if (!capture_ || !capture_->waveField)
    return;
  const Capture& capture = *capture_;
  figures.disturbanceGrid = capture.grid;
  if (capture.halfTurn) {
    figures.waveFieldDisturbance = capture.halfTurn;
  } else if (!capture.middleCandidates.empty()) {
    const double middle = 0.5 * (result.series.time.front() + result.series.time.back());
    const render::DisturbanceSnapshot* best = &capture.middleCandidates.front();
    for (const render::DisturbanceSnapshot& candidate : capture.middleCandidates)
      if (std::abs(candidate.time - middle) < std::abs(best->time - middle))
        best = &candidate;
    figures.waveFieldDisturbance = *best;
  }
}

void ManeuverFrames::write(const maneuvering::ManeuverResult& result, const coupling::EarthWave* wave,
                           const std::optional<mesh::PanelMesh>& hull, ProgressSink* progress) const {
  if (!requested())
    return;
  if (!hull)
    throw InputError("--frames: ship '" + result.shipName + "' has no hull mesh to draw (warning above)");
  render::ManeuverFrameOptions options;
  options.hull = *hull;
  options.size = render::parseImageSize(flags_.size.value_or(kDefaultFrameSize));
  options.progress = progress;
  if (wave && wave->amplitude > 0.0)
    options.wave = render::IncidentWave{wave->amplitude, wave->waveNumber, wave->omega, wave->direction};
  const bool direct = capture_ && capture_->schedule;
  if (direct) {
    options.disturbanceGrid = capture_->grid;
    options.disturbances = capture_->frames;
    for (const render::DisturbanceSnapshot& snapshot : capture_->frames)
      options.times.push_back(snapshot.time);
  } else {
    options.times = render::frameTimes(result, interval_);
  }
  const std::vector<render::ManeuverFrame> frames =
      render::writeManeuverFrames(result, *flags_.directory, options);

  writeFileAtomically(std::filesystem::path(*flags_.directory) / "frames.csv", [&](std::ostream& csv) {
    csv << "index,time_s,x_m,y_m,psi_deg";
    if (direct)
      csv << ",disturbance_max_near_m,disturbance_max_outer_m";
    csv << '\n' << std::setprecision(10);
    for (const render::ManeuverFrame& frame : frames) {
      csv << frame.index << ',' << frame.time << ',' << frame.pose.x << ',' << frame.pose.y << ','
          << radiansToDegrees(frame.pose.heading);
      if (direct) {
        const Eigen::VectorXd& distance = capture_->distanceFromWaterline;
        double outer = 0.0;
        for (Eigen::Index p = 0; p < distance.size(); ++p)
          outer = std::max(outer, kOuterFraction * distance(p));
        const Eigen::VectorXd& elevation = capture_->frames[frame.index].elevation;
        double nearMaximum = 0.0;
        double outerMaximum = 0.0;
        for (Eigen::Index p = 0; p < elevation.size(); ++p) {
          if (distance(p) <= kNearLengths * result.lpp)
            nearMaximum = std::max(nearMaximum, std::abs(elevation(p)));
          if (distance(p) >= outer)
            outerMaximum = std::max(outerMaximum, std::abs(elevation(p)));
        }
        csv << ',' << nearMaximum << ',' << outerMaximum;
      }
      csv << '\n';
    }
  });
}

#else

struct ManeuverFrames::Capture {};

ManeuverFrames::ManeuverFrames(const FrameFlags& flags, bool, double, double,
                               const coupling::DirectWaveLoads*)
    : flags_(flags) {
  if (requested())
    throw InputError(
        "--frames: this helmwave-cli was built without the render library "
        "(configure with -DHELMWAVE_BUILD_RENDER=ON)");
}

ManeuverFrames::~ManeuverFrames() = default;

void ManeuverFrames::attach(maneuvering::ManeuverSettings&) {}

void ManeuverFrames::write(const maneuvering::ManeuverResult&, const coupling::EarthWave*,
                           const std::optional<mesh::PanelMesh>&, ProgressSink*) const {}

#endif

}  // namespace helmwave::cli
