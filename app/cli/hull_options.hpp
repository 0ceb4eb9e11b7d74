#pragma once
/// @file hull_options.hpp
/// @brief The hull options of every command that takes `--hull SPEC` (mesh, hydrostatics, basic-flow,
/// radiation, seakeeping, render), declared once so that every command names, documents and loads them the
/// same way; and the water density option of the commands that compute loads.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/io/hull_loader.hpp"

namespace helmwave::cli {

/// The values of the hull options, as given on the command line.
struct HullOptions {
  std::string spec;             ///< --hull SPEC: built-in name[:key=value,...] or mesh file
  std::optional<int> panels;    ///< --panels: target wetted panel count (mesh files: refined or coarsened)
  std::optional<double> draft;  ///< --draft [m], keel to waterline
  double trimDegrees = 0.0;     ///< --trim [deg], positive bow down (0 where the command has no --trim)
  double scale = 1.0;           ///< --scale: factor on a mesh file's coordinates (1 where not offered)
  int sideStrips = 1;           ///< --side-strips: strips in depth per side panel of a mesh file
  std::optional<double> waterlineRowDepth;  ///< --waterline-row-depth [m]: top strip of a mesh file (0: none)
  std::optional<double> kg;                 ///< --kg [m]: centre of gravity above the keel (where offered)

  /// The loader's options: panels, draft, trim, scale, side strips and waterline row depth.
  io::HullLoadOptions loadOptions() const;
  /// io::loadHull(spec, loadOptions()): the hull built or read, floated and clipped at the waterline.
  io::LoadedHull load() const;
};

/// Which of the optional hull options a command offers; the differences between commands are explicit here.
struct HullOptionChoice {
  /// Offers --trim and --scale (mesh, hydrostatics: the commands that report the floating hull itself).
  bool trimAndScale = false;
  /// Offers --kg when not empty: its help is "centre of gravity above the keel [m]" followed by this text,
  /// which says what KG does in the command or what holds without it (e.g. " (rotation centre)").
  std::string kgUse;
};

/// Adds --hull (required), --panels, --side-strips, --draft and, as chosen, --trim, --scale and --kg, bound
/// to hull; and the built-in hulls' catalogue (mesh::builtinHullSpecHelp) as the command's footer.
void addHullOptions(CLI::App* command, HullOptions& hull, const HullOptionChoice& choice = {});

/// Adds --rho, the water density [kg/m^3], bound to rho (its value is the default shown).
void addWaterDensityOption(CLI::App* command, double& rho);

/// Throws InputError naming --rho and the value unless rho [kg/m^3] is positive.
void requirePositiveDensity(double rho);

/// Loading sanity (never refusing): the warnings for a KG below the keel (negative), a GMt larger than the
/// beam or negative, and radii of gyration [m] (RXX, RYY, RZZ) outside 0.1-0.5 of the hull's extent (RXX
/// against the beam, RYY and RZZ against the length). kg [m] above the keel; radii only where the command
/// uses them. Each warning is printed on stderr as "helmwave-cli: warning: ..." and returned.
std::vector<std::string> warnImplausibleLoading(const io::LoadedHull& hull, const std::optional<double>& kg,
                                                const std::optional<Eigen::Vector3d>& radii = std::nullopt);

/// A time-domain result that did not settle, said on stderr as well as in the JSON: "helmwave-cli: warning:
/// ... did not settle within the N simulated periods ... try --periods 2N". The solver does not estimate how
/// many periods the transient needs; doubling is the suggestion.
void warnIfUnsettled(bool settled, int simulatedPeriods, const std::string& what);

/// Prints the hull's description and its notes (one "  note: ..." line each) on stdout.
void printHullHeading(const io::LoadedHull& hull);

}  // namespace helmwave::cli
