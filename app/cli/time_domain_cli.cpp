#include "app/cli/time_domain_cli.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"

namespace helmwave::cli {

seakeeping::TimeDomainOptions timeDomainCliDefaults() {
  seakeeping::TimeDomainOptions numerics;
  numerics.stepsPerPeriod = 0;
  return numerics;
}

void addTimeDomainNumericsOptions(CLI::App* command, seakeeping::TimeDomainOptions& numerics,
                                  const std::string& periodsHelp) {
  command
      ->add_option("--fs-panels-per-wavelength", numerics.grid.panelsPerWavelength,
                   "free-surface panels per wave length (0 = automatic: 12 at zero speed and with "
                   "--omega-range, 8 at forward speed; docs/seakeeping-convergence.md)")
      ->capture_default_str();
  command
      ->add_option("--fs-panels-around", numerics.grid.panelsAround,
                   "target number of free-surface panels around the waterline (0 = automatic: one per "
                   "waterline segment of the hull mesh, at least 32); each segment is split into the same "
                   "whole number of parts")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--fs-domain", numerics.grid.domainWavelengths,
                   "free-surface extent [wave lengths] (0 = automatic: 3 at zero speed, 2 at forward speed "
                   "and with --omega-range; at least 1 ship length)")
      ->capture_default_str();
  command
      ->add_option(
          "--fs-beach", numerics.grid.beachWavelengths,
          "damping-beach width [wave lengths] (0 = automatic: 1.5 at zero speed and at least 0.75 ship "
          "lengths, the domain growing to keep it 1.5 wave lengths out; 1 at forward speed and with "
          "--omega-range)")
      ->capture_default_str();
  command
      ->add_option(
          "--fs-beach-strength", numerics.grid.beachStrength,
          "damping-beach strength alpha in nu = alpha omega ((s - s0) / lambda)^2 (0 = automatic: at "
          "zero speed 0.2 on a beach of 1.5 wave lengths or more and 0.2 (1.5 / W)^3 on a shorter one of W, "
          "so that the outer edge reflects no more than on the default beach; 1 at forward speed and with "
          "--omega-range); a weaker beach reflects less from its rise (at rest 0.2 takes the "
          "single-frequency ripple with the beach position from 2-8 % at alpha 1 to 0.4-0.8 %), too weak a "
          "one lets the outer edge reflect (docs/radiation-curves.md, \"The beach strength at rest\")")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option_function<std::string>(
          "--fs-first-spacing",
          [&numerics](const std::string& value) {
            const bool keyword = value == "hull-row" || value == "auto" || value == "segment";
            numerics.grid.firstSpacing = keyword ? 0.0 : std::stod(value);
            const bool automatic = value == "auto" || (!keyword && numerics.grid.firstSpacing == 0.0);
            numerics.firstSpacingFromHullRow = value == "hull-row";
            numerics.firstSpacingFromHullRowAtZeroSpeed = automatic;
          },
          "first radial spacing of the free-surface grid [m], or: auto (or 0) = at zero speed the height of "
          "the hull's top panel row when shorter than the waterline segment, at forward speed the "
          "segment length; segment = the waterline segment length; hull-row = the height of the top hull "
          "panel row at any speed. The panels on both sides of the waterline should be small and alike "
          "(docs/seakeeping-hemisphere.md)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            if (value == "hull-row" || value == "auto" || value == "segment")
              return {};
            try {
              std::size_t used = 0;
              const double spacing = std::stod(value, &used);
              if (used == value.size() && spacing >= 0.0 && std::isfinite(spacing))
                return {};
            } catch (const std::exception&) {
            }
            return "must be auto, segment, hull-row or a spacing >= 0 in metres, got " + value;
          },
          "METRES|auto|segment|hull-row"))
      ->default_str("auto");
  command->add_option("--steps-per-period", numerics.stepsPerPeriod, "time steps per period (0 = automatic)")
      ->capture_default_str();
  command->add_option("--periods", numerics.periods, periodsHelp)->capture_default_str();
  command
      ->add_option("--ramp-periods", numerics.rampPeriods,
                   "length of the start-up ramp of the forcing in encounter periods (a smooth 0.5 (1 - cos) "
                   "ramp); a longer ramp excites less of the free modes' own transient (roll)")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  command
      ->add_option_function<std::string>(
          "--free-surface",
          [&numerics](const std::string& name) {
            numerics.linearisation = name == "double-body" ? seakeeping::FreeSurfaceLinearisation::DoubleBody
                                     : name == "encounter-frequency"
                                         ? seakeeping::FreeSurfaceLinearisation::EncounterFrequency
                                         : seakeeping::FreeSurfaceLinearisation::NeumannKelvin;
          },
          "linearisation of the free-surface and body conditions at forward speed: double-body (double-body "
          "basic flow: its velocity in the convective terms, d2Phi/dz2 in the kinematic condition, its "
          "m-terms on the hull; the validated default, docs/seakeeping-wigley.md), neumann-kelvin (uniform "
          "stream) or encounter-frequency (the zero-speed free surface at omega_e with the uniform stream's "
          "m-terms on the hull: the model of strip theory and of zero-speed Green-function codes, for "
          "comparison with them, docs/seakeeping-s175.md); recorded in the output")
      ->check(CLI::IsMember({"neumann-kelvin", "double-body", "encounter-frequency"}))
      ->default_str(seakeeping::linearisationName(numerics.linearisation));
  command
      ->add_option_function<std::string>(
          "--convective-force",
          [&numerics](const std::string& name) {
            numerics.convectiveForce = name == "pressure-integral"
                                           ? seakeeping::ConvectiveForceForm::PressureIntegral
                                       : name == "tuck-m-terms" ? seakeeping::ConvectiveForceForm::TuckMTerms
                                                                : seakeeping::ConvectiveForceForm::Automatic;
          },
          "evaluation of the convective force rho int (W.grad phi) n dS at forward speed: tuck-m-terms "
          "(-rho int m phi dS by Tuck's theorem; the form the Timman-Newman relations hold for), "
          "pressure-integral (W.grad phi on the hull panels) or automatic (tuck-m-terms with the double "
          "body, "
          "pressure-integral with neumann-kelvin); the form used is recorded in the output")
      ->check(CLI::IsMember({"automatic", "tuck-m-terms", "pressure-integral"}))
      ->default_str(seakeeping::convectiveForceFormName(numerics.convectiveForce));
  command
      ->add_option_function<std::string>(
          "--solve-precision",
          [&numerics](const std::string& name) {
            numerics.solvePrecision =
                name == "double" ? bem::SolvePrecision::Double : bem::SolvePrecision::Single;
          },
          "precision of the influence matrix, its LU factors and the output rows: single (half the memory "
          "and about half the time per step; results within about 1e-6 of double, docs/seakeeping.md) or "
          "double")
      ->check(CLI::IsMember({"single", "double"}))
      ->default_str(numerics.solvePrecision == bem::SolvePrecision::Single ? "single" : "double");
}

void printEstimateOnStderr(seakeeping::TimeDomainOptions& numerics) {
  const int periods = numerics.periods;
  const int periodLimit = numerics.periodLimit;
  numerics.estimateReady = [periods, periodLimit](const seakeeping::ResourceEstimate& estimate) {
    // On a terminal the progress bar may be drawn on the current line: overwrite it, the bar redraws below.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    std::string extension;
    if (periodLimit > periods) {
      extension = " for " + std::to_string(periods) +
                  " periods; a record that has not settled is extended, up to " +
                  std::to_string(periodLimit) + " periods";
    }
    std::fprintf(stderr, "%sestimate: %s%s%s\n", terminal ? "\r" : "",
                 seakeeping::describeEstimate(estimate).c_str(), extension.c_str(), terminal ? "\033[K" : "");
    std::fflush(stderr);
  };
}

void warnIfShortBeachAtRest(const seakeeping::TimeDomainOptions& settings) {
  const double width = settings.grid.beachWavelengths;
  if (seakeeping::hasConvectedFreeSurface(settings) || !(width > 0.0) ||
      width >= seakeeping::kShortestRestBeachWavelengths)
    return;
  std::ostringstream message;
  message << "helmwave-cli: warning: --fs-beach " << width << ": at zero speed a beach narrower than "
          << seakeeping::kShortestRestBeachWavelengths
          << " wave length ripples with its position at any strength (sway damping +-4-7 % on 0.75 wave "
             "lengths, 7-12 % off on 0.5); give at least "
          << seakeeping::kShortestRestBeachWavelengths << ", or leave the default "
          << seakeeping::kRestBeachWavelengths << " (docs/radiation-curves.md)\n";
  std::cerr << message.str();
}

void prepareSingleFrequencyRun(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given) {
  applyPeriodLimitDefault(settings, given);
  warnIfShortBeachAtRest(settings);
  printEstimateOnStderr(settings);
}

void addEstimateToJson(const seakeeping::DiscretisationReport& report, nlohmann::json& json) {
  json["estimated_memory_bytes"] = report.estimate.memoryBytes;
  json["estimated_seconds"] = report.estimate.seconds;
}

seakeeping::RadiationCurveOptions parseOmegaRange(const std::string& text) {
  seakeeping::RadiationCurveOptions band;
  const auto fail = [&text]() {
    throw InputError("--omega-range '" + text + "': expected MIN:MAX:N (rad/s, 0 < MIN < MAX, N >= 2)");
  };
  const std::size_t first = text.find(':');
  const std::size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos)
    fail();
  try {
    std::size_t used = 0;
    band.omegaMin = std::stod(text.substr(0, first), &used);
    if (used != first)
      fail();
    const std::string maxText = text.substr(first + 1, second - first - 1);
    band.omegaMax = std::stod(maxText, &used);
    if (used != maxText.size())
      fail();
    const std::string countText = text.substr(second + 1);
    band.count = std::stoi(countText, &used);
    if (used != countText.size())
      fail();
  } catch (const std::logic_error&) {
    fail();
  }
  if (!(band.omegaMin > 0.0 && band.omegaMax > band.omegaMin && band.count >= 2))
    fail();
  return band;
}

GivenNumericFlags givenNumericFlags(const CLI::App* command) {
  GivenNumericFlags given;
  given.domain = command->count("--fs-domain") > 0;
  given.beach = command->count("--fs-beach") > 0;
  given.firstSpacing = command->count("--fs-first-spacing") > 0;
  given.periods = command->count("--periods") > 0;
  return given;
}

void applyPeriodLimitDefault(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given) {
  if (!given.periods)
    settings.periodLimit = kAutomaticPeriodLimit;
}

void applyCurveDefaults(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given) {
  if (!given.domain)
    settings.grid.domainWavelengths = 2.0;
  if (!given.beach)
    settings.grid.beachWavelengths = 1.0;
  if (!given.firstSpacing)
    settings.firstSpacingFromHullRow = true;
}

void addDiscretisationToJson(const seakeeping::DiscretisationReport& report, nlohmann::json& json) {
  json["hull_panels"] = report.hullPanels;
  json["free_surface_panels"] = report.freeSurfacePanels;
  json["time_step_s"] = report.timeStep;
  json["free_surface_grid"] = {{"panels_per_wavelength", report.panelsPerWavelength},
                               {"domain_wavelengths", report.domainWavelengths},
                               {"beach_wavelengths", report.beachWavelengths},
                               {"beach_strength", report.beachStrength},
                               {"domain_size_m", report.domainSize},
                               {"first_spacing_m", report.firstSpacing}};
  json["steps"] = report.steps;
  json["setup_seconds"] = report.setupSeconds;
  json["seconds_per_step"] = report.stepSeconds;
  json["linearisation"] = report.linearisation;
  json["convective_force"] = report.convectiveForce;
  json["solve_precision"] = report.solvePrecision;
  addEstimateToJson(report, json);
}

void warnRecordCutAtGrowth(const std::string& what, const std::string& excitation, double detectedAt,
                           double cutAt, double tailRatio) {
  std::cerr << "warning: the " << what << " force grew again after the " << excitation
            << " had passed (detected at t = " << detectedAt
            << " s: a slow free-surface instability); the record was cut at t = " << cutAt
            << " s where it was quietest (tail " << tailRatio << " of its peak)\n";
}

void writeForceRecordCsv(const std::filesystem::path& path, const std::string& columnName,
                         const std::vector<double>& times, const std::vector<double>& column,
                         const std::vector<seakeeping::Vector6d>& forces) {
  writeFileAtomically(path, [&](std::ostream& stream) {
    stream << "t_s," << columnName << ",F_surge,F_sway,F_heave,F_roll,F_pitch,F_yaw\n"
           << std::setprecision(10);
    for (std::size_t s = 0; s < times.size(); ++s) {
      stream << times[s] << "," << column[s];
      for (int i = 0; i < 6; ++i)
        stream << "," << forces[s](i);
      stream << "\n";
    }
  });
}

}  // namespace helmwave::cli
