#pragma once
/// @file ship_parameters.hpp
/// @brief The data of one ship for the MMG standard method (Yasukawa & Yoshimura 2015): principal
/// particulars, hull, propeller and rudder coefficients, steering gear. Read from a ship file
/// (resources/ships/NAME.json, format in docs/mmg.md); all lengths in m, masses in kg, angles in rad, speeds
/// in m/s.
///
/// The hull coefficients are always stored in the MMG standard's v'-form (v' = v_m/U, r' = r L/U, MMG frame:
/// y to starboard). Older drift-angle sets (beta = -v') are converted once, when the file is read.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace helmwave::maneuvering {

/// Non-dimensional hull force coefficients (MMG standard, v'-form). Forces by 1/2 rho L d U^2, yaw moment by
/// 1/2 rho L^2 d U^2.
struct HullCoefficients {
  double R0 = 0.0;  ///< R'_0, resistance coefficient on U^2 (X'_H = -R'_0 + ...)
  double Xvv = 0.0, Xvr = 0.0, Xrr = 0.0, Xvvvv = 0.0;
  double Yv = 0.0, Yr = 0.0, Yvvv = 0.0, Yvvr = 0.0, Yvrr = 0.0, Yrrr = 0.0;
  double Nv = 0.0, Nr = 0.0, Nvvv = 0.0, Nvvr = 0.0, Nvrr = 0.0, Nrrr = 0.0;
};

/// Wake fraction model of the propeller in maneuvering motion.
enum class WakeModel {
  /// MMG standard: (1 - w_P)/(1 - w_P0) = 1 + [1 - exp(-C1 |beta_P|)] (C2 - 1), C2 = C2+ (beta_P > 0) or C2-.
  Standard,
  /// Older form used for the S-175 data: w_P = w_P0 exp(C1 beta_P^2).
  ExponentialBetaSquared,
};

/// Propeller data.
struct PropellerParameters {
  double diameter = 0.0;                ///< D_P [m]
  double thrustDeduction = 0.0;         ///< t_P [-]
  double wakeStraight = 0.0;            ///< w_P0 [-]
  double k0 = 0.0, k1 = 0.0, k2 = 0.0;  ///< K_T(J) = k0 + k1 J + k2 J^2
  double xP = 0.0;                      ///< x'_P = x_P / L, longitudinal position [-] (negative aft)
  WakeModel wakeModel = WakeModel::Standard;
  double C1 = 0.0;       ///< wake change coefficient (meaning depends on wakeModel)
  double C2Plus = 1.0;   ///< C2 for beta_P > 0 (standard model only)
  double C2Minus = 1.0;  ///< C2 for beta_P <= 0 (standard model only)
};

/// Rudder and steering gear data.
struct RudderParameters {
  double area = 0.0;                         ///< A_R [m^2]
  double span = 0.0;                         ///< H_R [m]
  double steeringResistanceDeduction = 0.0;  ///< t_R [-]
  double aH = 0.0;                           ///< a_H, rudder force increase factor [-]
  double xH = 0.0;                           ///< x'_H, position of the additional lateral force [-]
  double xR = 0.0;                           ///< x'_R = -0.5 (rudder position) [-]
  double epsilon = 0.0;                      ///< (1 - w_R)/(1 - w_P) [-]
  double kappa = 0.0;                        ///< propeller race coefficient [-]
  double lR = 0.0;          ///< l'_R, effective longitudinal coordinate for flow straightening [-]
  double gammaPlus = 0.0;   ///< gamma_R for beta_R > 0 [-]
  double gammaMinus = 0.0;  ///< gamma_R for beta_R <= 0 [-]
  double fAlpha = 0.0;      ///< rudder lift gradient coefficient f_alpha [-]
  double eta = 0.0;         ///< D_P / H_R [-]
  double maxAngle = 0.0;    ///< steering limit |delta| <= maxAngle [rad]
  double rate = 0.0;        ///< default steering rate [rad/s]
};

/// The seakeeping half of a ship, linked from its ship file (section "seakeeping"): the hull and the mass
/// distribution the panel method needs, so that one ship name gives both halves of the model.
struct SeakeepingLink {
  std::string hull;          ///< hull spec (built-in name such as "s175", or a mesh path as given)
  double kg = 0.0;           ///< KG, centre of gravity above the keel [m]
  double rollRadius = 0.0;   ///< k_xx, roll radius of gyration [m]
  double pitchRadius = 0.0;  ///< k_yy, pitch radius of gyration [m]
  double yawRadius = 0.0;    ///< k_zz, yaw radius of gyration [m]
  std::string source;        ///< provenance of these values
};

/// A ship for the MMG model. Dimensional values at the scale of this file (model or full scale).
struct MmgShip {
  std::string name;                     ///< file stem, e.g. "kvlcc2_l7"
  std::string description;              ///< human-readable
  std::string source;                   ///< provenance of the data
  std::string status;                   ///< "verified" or an explanation of why not ("UNVERIFIED: ...")
  double lpp = 0.0;                     ///< L_pp [m]
  double beam = 0.0;                    ///< B [m]
  double draft = 0.0;                   ///< d [m]
  double displacement = 0.0;            ///< volume displacement [m^3]
  double density = 0.0;                 ///< water density rho [kg/m^3]
  double mass = 0.0;                    ///< m [kg]
  double xG = 0.0;                      ///< centre of gravity forward of midship [m]
  double yawRadiusOfGyration = 0.0;     ///< k_zz about G [m]; I_zG = m k_zz^2
  double mx = 0.0, my = 0.0, Jz = 0.0;  ///< m'_x, m'_y (by 1/2 rho L^2 d), J'_z (by 1/2 rho L^4 d)
  double approachSpeed = 0.0;           ///< default approach speed U0 [m/s]
  HullCoefficients hull;
  PropellerParameters propeller;
  RudderParameters rudder;
  std::optional<SeakeepingLink> seakeeping;  ///< hull and mass distribution for the panel method, if linked

  /// I_zG = m k_zz^2 [kg m^2].
  double yawInertia() const { return mass * yawRadiusOfGyration * yawRadiusOfGyration; }
};

/// Reads a ship file. `spec` is a file path (contains '/' or ends in ".json") or the name of a built-in ship
/// in resources/ships/ ("kvlcc2_l7", "kvlcc2", "s175"). Throws InputError for an unknown name (listing the
/// known ones) and FileError / InputError naming the file and field for a bad file.
MmgShip loadShip(const std::string& spec);

/// Reads one ship file by path.
MmgShip loadShipFile(const std::filesystem::path& file);

/// The names of the ships in resources/ships/.
std::vector<std::string> builtInShipNames();

/// Froude scaling by the ratio lambda = L_target / L_source: lengths * lambda, areas * lambda^2, volume *
/// lambda^3, speeds * sqrt(lambda), rates / sqrt(lambda); non-dimensional coefficients unchanged. The mass
/// follows the target density: m = rho_target * volume.
MmgShip froudeScale(const MmgShip& source, double lambda, double targetDensity);

}  // namespace helmwave::maneuvering
