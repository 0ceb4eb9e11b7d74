#pragma once
/// @file wigley_support.hpp
/// @brief The coarse Wigley III model of the stepper and coupling tests: L 3 m, B 0.3 m, T 0.1875 m
/// (Journee's model), KG 0.170 m, radii of gyration 0.105 / 0.75 / 0.75 m, floating in water of density rho.

#include <Eigen/Core>

#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::testing {

/// The freely floating Wigley III with `panels` target hull panels, mass rho V about its centre of gravity
/// (above the centre of buoyancy at KG 0.170 m) and the hydrostatic restoring about it [SI].
inline seakeeping::SeakeepingBody coarseWigleyIII(int panels, double rho) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = panels;
  const auto hull =
      mesh::makeBuiltinHull(ParameterSpec::parse("wigley:L=3,B=0.3,T=0.1875,alpha=0"), meshOptions);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length;
  body.reference = seakeeping::floatingCentreOfGravity(hull.wetted.mesh, 0.170, hull.draft);
  const double mass = rho * seakeeping::computeHydrostatics(hull.wetted.mesh).volume;
  body.mass = seakeeping::rigidBodyMass(mass, Eigen::Vector3d(0.105, 0.75, 0.75));
  body.restoring = seakeeping::hydrostaticRestoring(hull.wetted.mesh, rho, body.reference, body.reference);
  return body;
}

}  // namespace helmwave::testing
