#pragma once
/// @file free_surface_grid.hpp
/// @brief The structured free-surface panel grid on z = 0 that moves with the ship.
///
/// An O-grid fitted to the hull waterline: ring 0 starts on the waterline itself (the waterline vertices,
/// each segment subdivided equally, so that the free-surface and hull panels share the waterline), and grid
/// lines run outward along straight rays from the waterline centroid; ring k is the waterline's offset curve
/// at distance s_k (FreeSurfaceGridOptions::offsetRings). The radial spacing s_k starts at the
/// waterline panel size and grows geometrically up to wavelength / panelsPerWavelength; the grid ends a
/// distance `domainSize` outside the waterline. In the outer `beachWidth` the Newtonian-cooling beach
/// nu(s) = alpha omega ((s - s0) / lambda)^2 (s = distance from the waterline, of the ring; s0 = start of
/// the beach) damps the outgoing waves (docs/seakeeping.md, shared method section 4).
///
/// Indexing: panel (i, k) with i = 0..around-1 counter-clockwise seen from above and k = 0..radial-1 outward
/// has index k * around + i. Panel normals point DOWN (-z), into the fluid.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::seakeeping {

/// Resolution, extent and beach of the free-surface grid. Defaults are documented in docs/seakeeping.md.
/// panelsPerWavelength, domainWavelengths and beachWavelengths are 0 by default: automatic, the values of
/// withAutomaticGridValues (a body at rest: 12, 3, 1.5 and a beach at least kRestMinimumBeachLengths ship
/// lengths wide; a moving body frame: 8, 2, 1).
struct FreeSurfaceGridOptions {
  /// Largest radial panel size as a fraction of the resolved wave length: size <= lambda_res / this [-]
  /// (0: automatic).
  double panelsPerWavelength = 0.0;
  /// Distance from the waterline to the outer edge, in wave lengths of the radiated wave [-] (0: automatic).
  double domainWavelengths = 0.0;
  /// Lower bound of the domain size, in ship lengths (waterline extent) [-].
  double minimumDomainLengths = 1.0;
  /// Width of the damping beach at the outer edge, in wave lengths [-] (0: automatic).
  double beachWavelengths = 0.0;
  /// Lower bound of the beach width, in ship lengths (waterline extent) [-] (0: none). When it widens the
  /// beach, the domain grows with it, so that the beach still starts (domainWavelengths - beachWavelengths)
  /// wave lengths from the waterline. withAutomaticGridValues sets kRestMinimumBeachLengths for a run at
  /// rest whose beach width is automatic.
  double minimumBeachLengths = 0.0;
  /// Beach strength alpha in nu = alpha omega ((s - s0)/lambda)^2 [-] (0: automatic, automaticBeachStrength:
  /// kRestBeachStrength at rest, raised on a beach shorter than kRestBeachWavelengths; kMovingBeachStrength
  /// in a moving frame and for broadband runs).
  double beachStrength = 0.0;
  /// Growth ratio of consecutive radial spacings [-] (> 1).
  double growthRatio = 1.12;
  /// Target number of panels around the waterline (0: one per waterline segment, at least 32) [-]. Each
  /// waterline segment is split into the same integer number of parts.
  int panelsAround = 0;
  /// First radial spacing [m] (0: the mean waterline segment length after subdivision). The constant-strength
  /// panels on either side of the hull/free-surface junction carry an error of first order in their size
  /// there; waterlinePanelHeight(hull) on a hull mesh graded toward the waterline keeps it small (the
  /// hemisphere's heave damping at K a = 3 goes from +14 % to +3 % against Hulme;
  /// docs/seakeeping-hemisphere.md).
  double firstSpacing = 0.0;
  /// When firstSpacing is given: use at most the mean waterline segment length (the automatic zero-speed
  /// start from the hull's top row, TimeDomainOptions::firstSpacingFromHullRowAtZeroSpeed, never makes the
  /// first ring wider than the segment-length start would).
  bool firstSpacingAtMostSegment = false;
  /// Broadband grids (radiation curves): distance from the waterline [m] out to which the radial spacing is
  /// capped at resolvedWaveLength / panelsPerWavelength; beyond it the spacing keeps growing by growthRatio
  /// up to radiatedWaveLength / panelsPerWavelength, so that the long waves of the band are resolved out to
  /// the beach while the short ones are resolved only where they can still travel back to the hull within the
  /// record. 0 (default): the cap holds over the whole domain.
  double fineZoneDistance = 0.0;
  /// Ring k at true distance s_k from the waterline (its offset curve, sampled along the rays; default) or
  /// along-ray distance s_k (the waterline shape translated along each ray). Along rays, the sharp bow of a
  /// slender hull repeats on every ring as a spike of sheared panels ahead of the stem, on which the discrete
  /// Dirichlet-to-Neumann map has complex eigenvalues: modes there grow slowly even at zero speed (e-folding
  /// 7-10 s on the S-175, docs/seakeeping.md "Why offset rings"). The offset curve is round ahead of the
  /// stem. On a circular waterline the two are the same grid.
  bool offsetRings = true;
  /// With offset rings: the vertices of ring k >= 1 are placed along the ring by arc length (the waterline
  /// vertex's fraction of the arc between anchor rays, the rays nearest +-x and +-y, is kept on every ring)
  /// instead of where each vertex's ray from the centroid crosses the ring (false). Along the rays, the rays
  /// through the waterline vertices near a sharp stem or stern are nearly parallel and leave strips 0.2 m
  /// wide on the S-175 (7 mm on the 3 m Wigley III) all the way to the outer edge; those strips set the
  /// stability limit of the time step. By arc length the round part of each ring ahead of the stem gets its
  /// share of the vertices (docs/seakeeping-convergence.md, "Rings by arc length"). On a circular waterline
  /// with equal segments the two are the same grid.
  bool arcLengthRings = true;
};

/// Automatic resolution, extent and beach for a body at rest: 12 panels per wave length, a domain of 3 and a
/// beach of 1.5 radiated wave lengths (the hemisphere's convergence study, docs/seakeeping-convergence.md).
inline constexpr double kRestPanelsPerWavelength = 12.0;
inline constexpr double kRestDomainWavelengths = 3.0;
inline constexpr double kRestBeachWavelengths = 1.5;
/// Beach strength at rest. nu rises over the 1.5 wave lengths to 0.45 omega: weak enough that its rise hardly
/// reflects (the single-frequency result moves by 0.4-0.8 % with the beach's position, 2-8 % at alpha 1),
/// strong enough that the outer edge does not (round trip through the beach exp(-28 alpha) = 0.4 % in
/// amplitude; at 0.1 the edge reflects and the spread is 10-18 %). docs/radiation-curves.md, "The beach
/// strength at rest".
inline constexpr double kRestBeachStrength = 0.2;
/// Lower bound of the automatic beach width at rest, in ship lengths (waterline extent) [-]: it acts on
/// waves shorter than half the ship (1.5 wave lengths < 0.75 ship lengths). Along a ship several wave lengths
/// long the radiated waves leave the side as nearly plane waves, and what the beach's rise reflects comes
/// back onto the hull without spreading. The MSS tanker's sway added mass at T 7.16 s (a wave a third of the
/// ship) rippled from +4.8 to +6.2 % against WAMIT with the position of a 1.5-wave-length beach and was +4.7
/// % on beaches of 2.5 and 4 wave lengths; this bound gives it a 2.3-wave-length beach
/// (docs/mesh-import-wamit.md, "A22 at 7.16 s").
inline constexpr double kRestMinimumBeachLengths = 0.75;
/// Below this beach width [radiated wave lengths] a beach at rest ripples with its position at any strength:
/// the sway damping B22 moves by +-4 % (Wigley III) and +-7 % (MSS tanker) with the beach's position on 0.75
/// wave lengths at automaticBeachStrength, by +-1.2 % and +-0.6 % on 1 wave length, by +-0.25 % on 1.5; a
/// 0.5-wave-length beach is 7-12 % off at its best strength (docs/radiation-curves.md, "A short beach at
/// rest"). The CLI warns below it.
inline constexpr double kShortestRestBeachWavelengths = 1.0;
/// The same in a moving body frame (forward speed, or a maneuvering slow state): the steady flow carries the
/// radiated waves downstream, and 8 panels per wave length, a domain of 2 and a beach of 1 wave length give
/// the S-175 at Fn 0.275 and the Wigley III at Fn 0.2 within 0.1 % of 12, 3 and 1.5 at a third to a fifth
/// of the unknowns (docs/seakeeping-convergence.md, "Defaults at forward speed").
inline constexpr double kMovingPanelsPerWavelength = 8.0;
inline constexpr double kMovingDomainWavelengths = 2.0;
inline constexpr double kMovingBeachWavelengths = 1.0;
/// Beach strength in a moving frame, and for broadband (radiation-curve) runs at any speed: their beach is
/// one wave length wide, where a round trip through it at alpha 1 is exp(-8.4) (0.2 % in amplitude) and
/// at 0.2 would be 19 %. At forward speed with tau > 1/4 this beach does not ripple (the Wigley III at
/// Fn 0.3: 0.1 % over four domains).
inline constexpr double kMovingBeachStrength = 1.0;

/// Which automatic grid values a run takes.
enum class GridDefaults {
  /// A single-frequency run of a body at rest: kRest* values, beach strength kRestBeachStrength.
  Rest,
  /// A moving body frame (forward speed, or a maneuvering slow state): kMoving* values.
  MovingFrame,
  /// A broadband (radiation-curve, wave-packet) run at any speed: the rest resolution, domain and beach
  /// width,
  /// with the moving frame's beach strength (its callers give it a one-wave-length beach).
  Broadband
};

/// The automatic beach strength [-] of a beach beachWavelengths [radiated wave lengths] wide. At rest,
/// kRestBeachStrength on a beach of kRestBeachWavelengths or more, and kRestBeachStrength
/// (kRestBeachWavelengths / beachWavelengths)^3 on a shorter one: the round trip through the beach attenuates
/// a wave by exp(-c alpha W^3) (c = 8.3), so this keeps the outer edge's reflection at the default beach's
/// 0.4 % in amplitude. At 0.2 a 0.75-wave-length beach let the edge reflect 50 % and halved the Wigley III's
/// sway damping; at 1.6 it is within 4 % of a long beach (docs/radiation-curves.md, "A short beach at rest").
/// Otherwise (moving frame, broadband) kMovingBeachStrength at any width: at forward speed the Wigley III's
/// A and B on a 0.75-wave-length beach at alpha 1 are within 1 % of a 1.5-wave-length one.
double automaticBeachStrength(GridDefaults kind, double beachWavelengths);

/// options with each automatic (zero) value of panelsPerWavelength, domainWavelengths, beachWavelengths and
/// beachStrength replaced by the value for the kind of run (the strength after the width:
/// automaticBeachStrength); given values are kept. An automatic beach at rest also gets
/// minimumBeachLengths = kRestMinimumBeachLengths (unless a larger one is given).
FreeSurfaceGridOptions withAutomaticGridValues(FreeSurfaceGridOptions options, GridDefaults kind);

/// The waterline of a wetted mesh as its own boundary: the closed loop of mesh edges on z = 0 used by exactly
/// one panel (vertices merged within 1e-9 of the mesh size first), longest loop if there are several. This
/// matches the hull panels exactly, which a separately sampled waterline may not (e.g. one that omits a sharp
/// stem vertex). Returns an empty matrix when no closed loop is found.
mesh::VertexMatrix meshWaterline(const mesh::PanelMesh& wetted);

/// Mean vertical extent [m] of the wetted-mesh panels that have an edge on the waterline z = 0 (the hull row
/// the free-surface grid meets), for FreeSurfaceGridOptions::firstSpacing. Throws MeshError when no panel
/// reaches z = 0 (a submerged body).
double waterlinePanelHeight(const mesh::PanelMesh& wetted);

/// The same, or nothing when no panel has an edge on z = 0 (a submerged body) or the mesh is empty.
std::optional<double> findWaterlinePanelHeight(const mesh::PanelMesh& wetted);

/// The free-surface grid and its difference operators.
class FreeSurfaceGrid {
 public:
  /// Builds the grid around waterline (N by 3, z = 0, counter-clockwise seen from above, star-shaped about
  /// its centroid). radiatedWaveLength [m] sets the domain and beach, resolvedWaveLength [m] (<= radiated)
  /// the largest panel size. Automatic (zero) options take the values for a body at rest
  /// (withAutomaticGridValues). Throws InputError for a bad option and MeshError for an unusable waterline.
  FreeSurfaceGrid(const mesh::VertexMatrix& waterline, double radiatedWaveLength, double resolvedWaveLength,
                  const FreeSurfaceGridOptions& options = {});

  /// The panels (normals -z, into the fluid).
  const mesh::PanelMesh& mesh() const { return mesh_; }
  Eigen::Index panelCount() const { return mesh_.panelCount(); }
  int around() const { return around_; }
  int radial() const { return radial_; }
  Eigen::Index index(int i, int k) const { return static_cast<Eigen::Index>(k) * around_ + i; }

  /// Distance of each panel centroid from the waterline along its ray [m] (#panels).
  const Eigen::VectorXd& distanceFromWaterline() const { return distance_; }
  /// Beach profile nu / omega = alpha ((s - s0)/lambda)^2 per panel [-] (#panels); zero inside the beach
  /// start.
  const Eigen::VectorXd& beachProfile() const { return beach_; }
  /// Distance from the waterline to the outer edge [m].
  double domainSize() const { return domainSize_; }
  /// Distance from the waterline at which the beach starts [m].
  double beachStart() const { return beachStart_; }
  /// Width of the damping beach [m] (domainSize() - beachStart()).
  double beachWidth() const { return domainSize_ - beachStart_; }
  /// Smallest panel side length [m] (for the stability limit).
  double minimumSpacing() const { return minimumSpacing_; }
  /// Largest radial spacing [m].
  double maximumRadialSpacing() const { return maximumRadialSpacing_; }
  /// Radial width of the first ring, the one that meets the hull at the waterline [m].
  double firstRadialSpacing() const { return firstRadialSpacing_; }

  /// The matrix D (#panels square) with (D f)_p ~ W . grad f at panel p for a uniform horizontal velocity
  /// W = (wx, wy) [m/s], by first-order upwind differences: each row uses the panel and the two grid
  /// neighbours (one along the ring, one along the ray) whose offsets enclose the upstream direction -W, so
  /// that D is exact for linear fields and monotone (diagonal >= 0, neighbours <= 0). Where no such pair
  /// exists (inflow at the hull or the outer edge) the ray derivative is taken as zero. The explicit update
  /// is stable for dt * max_p D_pp <= 1 (the convective Courant condition).
  Eigen::SparseMatrix<double> convectiveOperator(double wx, double wy) const;
  /// The same for a velocity field W varying over the grid: one row (wx, wy) [m/s] per panel (#panels x 2),
  /// e.g. the double-body relative velocity on z = 0.
  Eigen::SparseMatrix<double> convectiveOperator(const Eigen::MatrixX2d& velocity) const;

 private:
  /// Moves the vertices of rings 1.. along their offset curves to the arc-length positions
  /// (FreeSurfaceGridOptions::arcLengthRings); the anchor vertices and ring 0 stay.
  void placeRingVerticesByArcLength(const Eigen::Vector2d& centre, const std::vector<Eigen::Vector2d>& rays,
                                    const std::vector<Eigen::Vector2d>& inner,
                                    const std::vector<double>& stations, double outermost,
                                    mesh::VertexMatrix& vertices) const;

  mesh::PanelMesh mesh_;
  int around_ = 0;
  int radial_ = 0;
  Eigen::VectorXd distance_;
  Eigen::VectorXd beach_;
  double domainSize_ = 0.0;
  double beachStart_ = 0.0;
  double minimumSpacing_ = 0.0;
  double maximumRadialSpacing_ = 0.0;
  double firstRadialSpacing_ = 0.0;
};

}  // namespace helmwave::seakeeping
