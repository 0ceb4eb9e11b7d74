#pragma once
/// @file seakeeping_body.hpp
/// @brief The floating body of the wave commands (seakeeping, drift-table), built once the same way: mode
/// list, radii of gyration, centre of gravity from KG, mass, restoring.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <string>

#include "app/cli/hull_options.hpp"
#include "core/io/hull_loader.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::cli {

/// The body options of the wave commands: free modes, radii of gyration, roll damping.
struct FloatingBodyOptions {
  std::string dofs = "heave,pitch";  ///< --dofs
  std::string radii;                 ///< --radii-of-gyration RXX,RYY,RZZ [m] (empty: 0.35 B, 0.25 L, 0.25 L)
  double rollDamping = 0.0;          ///< --roll-damping, fraction of critical
};

/// Adds --dofs, --radii-of-gyration and --roll-damping, bound to body (its values are the defaults shown).
void addFloatingBodyOptions(CLI::App* command, FloatingBodyOptions& body);

/// --dofs: comma list of surge,sway,heave,roll,pitch,yaw, or all, or none; InputError naming a bad mode.
seakeeping::MotionModes parseModes(const std::string& text);

/// --radii-of-gyration RXX,RYY,RZZ [m]; empty: 0.35 B, 0.25 L, 0.25 L.
Eigen::Vector3d parseRadii(const std::string& text, double length, double beam);

/// The freely floating body of a loaded hull: centre of gravity above the centre of buoyancy at KG (default:
/// on the waterline), mass rho V, radii of gyration (warned on stderr when implausible), hydrostatic
/// restoring about the centre of gravity, linear roll damping as a fraction of critical (InputError outside
/// [0, 1)).
seakeeping::SeakeepingBody makeFloatingBody(const io::LoadedHull& hull, const HullOptions& options,
                                            const FloatingBodyOptions& body, double rho);

}  // namespace helmwave::cli
