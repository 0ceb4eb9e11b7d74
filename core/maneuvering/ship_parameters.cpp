#include "core/maneuvering/ship_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/resources.hpp"
#include "core/maneuvering/json_reading.hpp"

namespace helmwave::maneuvering {
namespace {

constexpr int kShipFormatVersion = 1;

/// Reads the hull coefficients, converting drift-angle form (beta = -v') to v'-form once: a term with an odd
/// power of v' changes sign, a term with an even power does not.
HullCoefficients readHull(const JsonSection& hull) {
  hull.rejectUnknownKeys({"form",
                          "resistance_on",
                          "as_found_includes",
                          "note",
                          "R0",
                          "Xvv",
                          "Xvr",
                          "Xrr",
                          "Xvvvv",
                          "Yv",
                          "Yr",
                          "Yvvv",
                          "Yvvr",
                          "Yvrr",
                          "Yrrr",
                          "Nv",
                          "Nr",
                          "Nvvv",
                          "Nvvr",
                          "Nvrr",
                          "Nrrr"});
  const std::string form = hull.optionalString("form").value_or("v_prime");
  if (form != "v_prime" && form != "drift_angle") {
    throw InputError(hull.where("form") + " = \"" + form + "\" must be \"v_prime\" or \"drift_angle\"");
  }
  const std::string resistanceOn = hull.optionalString("resistance_on").value_or("U2");
  if (resistanceOn != "U2" && resistanceOn != "u2") {
    throw InputError(hull.where("resistance_on") + " = \"" + resistanceOn + "\" must be \"U2\" or \"u2\"");
  }
  // Terms the source folded into a coefficient (e.g. added-mass terms) and that this model carries
  // separately.
  auto asFound = [&](const std::string& key) {
    double value = hull.number(key);
    if (hull.has("as_found_includes")) {
      const JsonSection included = hull.section("as_found_includes");
      if (included.has(key)) {
        value -= included.number(key);
      }
    }
    return value;
  };
  const double odd = form == "drift_angle" ? -1.0 : 1.0;  // sign of a term odd in v'
  HullCoefficients c;
  c.R0 = hull.number("R0");
  c.Xvv = asFound("Xvv");
  c.Xvr = odd * asFound("Xvr");
  c.Xrr = asFound("Xrr");
  c.Xvvvv = hull.has("Xvvvv") ? asFound("Xvvvv") : 0.0;
  c.Yv = odd * asFound("Yv");
  c.Yr = asFound("Yr");
  c.Yvvv = odd * asFound("Yvvv");
  c.Yvvr = asFound("Yvvr");
  c.Yvrr = odd * asFound("Yvrr");
  c.Yrrr = asFound("Yrrr");
  c.Nv = odd * asFound("Nv");
  c.Nr = asFound("Nr");
  c.Nvvv = odd * asFound("Nvvv");
  c.Nvvr = asFound("Nvvr");
  c.Nvrr = odd * asFound("Nvrr");
  c.Nrrr = asFound("Nrrr");
  if (resistanceOn == "u2") {
    // -R'_0 u^2 = -R'_0 U^2 + R'_0 v^2 exactly (u^2 + v^2 = U^2): move the second part into X'_vv.
    c.Xvv += c.R0;
  }
  if (c.R0 < 0.0) {
    throw InputError(hull.where("R0") + " must be >= 0 (resistance)");
  }
  return c;
}

PropellerParameters readPropeller(const JsonSection& section) {
  section.rejectUnknownKeys({"diameter_m", "tP", "wP0", "kt", "xP", "wake_model", "note"});
  PropellerParameters p;
  p.diameter = section.numberInRange("diameter_m", 1e-6, 1e3);
  p.thrustDeduction = section.numberInRange("tP", 0.0, 0.99);
  p.wakeStraight = section.numberInRange("wP0", 0.0, 0.99);
  p.xP = section.numberInRange("xP", -1.0, 1.0);
  const auto& kt = section.raw("kt");
  if (!kt.is_array() || kt.size() != 3 || !kt[0].is_number() || !kt[1].is_number() || !kt[2].is_number()) {
    throw InputError(section.where("kt") + " must be [k0, k1, k2] (K_T = k0 + k1 J + k2 J^2)");
  }
  p.k0 = kt[0].get<double>();
  p.k1 = kt[1].get<double>();
  p.k2 = kt[2].get<double>();
  if (p.k0 <= 0.0) {
    throw InputError(section.where("kt") + ": k0 must be > 0 (thrust at J = 0)");
  }
  const JsonSection wake = section.section("wake_model");
  const std::string type = wake.string("type");
  if (type == "standard") {
    wake.rejectUnknownKeys({"type", "C1", "C2_plus", "C2_minus", "note"});
    p.wakeModel = WakeModel::Standard;
    p.C1 = wake.numberInRange("C1", 0.0, 100.0);
    p.C2Plus = wake.numberInRange("C2_plus", 0.0, 10.0);
    p.C2Minus = wake.numberInRange("C2_minus", 0.0, 10.0);
  } else if (type == "exp_beta_squared") {
    wake.rejectUnknownKeys({"type", "C1", "note"});
    p.wakeModel = WakeModel::ExponentialBetaSquared;
    p.C1 = wake.numberInRange("C1", -1000.0, 0.0);
  } else {
    throw InputError(wake.where("type") + " = \"" + type + "\" must be \"standard\" or \"exp_beta_squared\"");
  }
  return p;
}

RudderParameters readRudder(const JsonSection& section, double propellerDiameter) {
  section.rejectUnknownKeys({"area_m2", "span_m", "tR", "aH", "xH", "xR", "epsilon", "kappa", "lR",
                             "gammaR_plus", "gammaR_minus", "f_alpha", "eta", "max_angle_deg", "rate_deg_s",
                             "note"});
  RudderParameters r;
  r.area = section.numberInRange("area_m2", 1e-9, 1e4);
  r.span = section.numberInRange("span_m", 1e-6, 1e3);
  r.steeringResistanceDeduction = section.numberInRange("tR", 0.0, 0.99);
  r.aH = section.numberInRange("aH", -1.0, 5.0);
  r.xH = section.numberInRange("xH", -1.0, 1.0);
  r.xR = section.numberInRange("xR", -1.0, 1.0);
  r.epsilon = section.numberInRange("epsilon", 0.0, 5.0);
  r.kappa = section.numberInRange("kappa", 0.0, 5.0);
  r.lR = section.numberInRange("lR", -5.0, 5.0);
  r.gammaPlus = section.numberInRange("gammaR_plus", 0.0, 5.0);
  r.gammaMinus = section.numberInRange("gammaR_minus", 0.0, 5.0);
  r.fAlpha = section.numberInRange("f_alpha", 0.0, 20.0);
  r.eta = section.has("eta") ? section.numberInRange("eta", 0.0, 5.0) : propellerDiameter / r.span;
  r.maxAngle = degreesToRadians(section.numberInRange("max_angle_deg", 1.0, 90.0));
  r.rate = degreesToRadians(section.numberInRange("rate_deg_s", 1e-3, 1000.0));
  return r;
}

/// The optional "seakeeping" section: {"hull", "kg_m", "radii_of_gyration_m": {"roll", "pitch", "yaw"},
/// "source"}.
std::optional<SeakeepingLink> readSeakeepingLink(const JsonSection& top) {
  if (!top.has("seakeeping")) {
    return std::nullopt;
  }
  const JsonSection section = top.section("seakeeping");
  section.rejectUnknownKeys({"hull", "kg_m", "radii_of_gyration_m", "source", "note"});
  SeakeepingLink link;
  link.hull = section.string("hull");
  if (link.hull.empty()) {
    throw InputError(section.where("hull") + " must name a hull (e.g. \"s175\")");
  }
  link.kg = section.numberInRange("kg_m", 1e-6, 1e4);
  const JsonSection radii = section.section("radii_of_gyration_m");
  radii.rejectUnknownKeys({"roll", "pitch", "yaw", "note"});
  link.rollRadius = radii.numberInRange("roll", 1e-6, 1e4);
  link.pitchRadius = radii.numberInRange("pitch", 1e-6, 1e4);
  link.yawRadius = radii.numberInRange("yaw", 1e-6, 1e4);
  link.source = section.string("source");
  return link;
}

MmgShip readFullShip(const JsonSection& top, const std::string& name) {
  top.rejectUnknownKeys({"format", "format_version", "name", "description", "source", "status", "principal",
                         "added_mass", "hull", "propeller", "rudder", "approach_speed_m_s", "seakeeping",
                         "note"});
  MmgShip ship;
  ship.name = name;
  ship.description = top.optionalString("description").value_or(name);
  ship.source = top.string("source");
  ship.status = top.string("status");

  const JsonSection principal = top.section("principal");
  principal.rejectUnknownKeys({"lpp_m", "beam_m", "draft_m", "displacement_m3", "density_kg_m3", "mass_kg",
                               "xg_m", "yaw_radius_of_gyration_lpp", "note"});
  ship.lpp = principal.numberInRange("lpp_m", 1e-3, 1e4);
  ship.beam = principal.numberInRange("beam_m", 1e-3, 1e4);
  ship.draft = principal.numberInRange("draft_m", 1e-3, 1e3);
  ship.displacement = principal.numberInRange("displacement_m3", 1e-9, 1e9);
  ship.density = principal.numberInRange("density_kg_m3", 500.0, 2000.0);
  ship.mass = principal.has("mass_kg") ? principal.numberInRange("mass_kg", 1e-6, 1e12)
                                       : ship.density * ship.displacement;
  ship.xG = principal.numberInRange("xg_m", -ship.lpp / 2, ship.lpp / 2);
  ship.yawRadiusOfGyration = principal.numberInRange("yaw_radius_of_gyration_lpp", 0.05, 1.0) * ship.lpp;

  const JsonSection addedMass = top.section("added_mass");
  addedMass.rejectUnknownKeys({"mx", "my", "Jz", "note"});
  ship.mx = addedMass.numberInRange("mx", 0.0, 10.0);
  ship.my = addedMass.numberInRange("my", 0.0, 10.0);
  ship.Jz = addedMass.numberInRange("Jz", 0.0, 10.0);

  ship.hull = readHull(top.section("hull"));
  ship.propeller = readPropeller(top.section("propeller"));
  ship.rudder = readRudder(top.section("rudder"), ship.propeller.diameter);
  ship.approachSpeed = top.numberInRange("approach_speed_m_s", 1e-6, 100.0);
  ship.seakeeping = readSeakeepingLink(top);
  return ship;
}

MmgShip readShipFile(const std::filesystem::path& file, int depth) {
  if (depth > 4) {
    throw InputError(file.string() + ": 'froude_scaled_from' chain is too deep (a cycle?)");
  }
  const nlohmann::json document = readJsonFile(file);
  const JsonSection top(document, file.string(), "");
  const std::string format = top.string("format");
  if (format != "helmwave-ship") {
    throw InputError(top.where("format") + " = \"" + format + "\" must be \"helmwave-ship\"");
  }
  const double version = top.number("format_version");
  if (version != kShipFormatVersion) {
    throw InputError(top.where("format_version") + " = " + std::to_string(version) + " is not supported (1)");
  }
  const std::string name = top.has("name") ? top.string("name") : file.stem().string();
  if (!top.has("froude_scaled_from")) {
    return readFullShip(top, name);
  }
  // A ship defined as the Froude-scaled version of another ship file (e.g. full scale from the model).
  top.rejectUnknownKeys({"format", "format_version", "name", "description", "source", "status",
                         "froude_scaled_from", "scale_ratio", "density_kg_m3", "seakeeping", "note"});
  const std::filesystem::path base = file.parent_path() / top.string("froude_scaled_from");
  std::error_code error;
  if (!std::filesystem::exists(base, error)) {
    throw InputError(top.where("froude_scaled_from") + ": file " + base.string() + " does not exist");
  }
  const MmgShip model = readShipFile(base, depth + 1);
  MmgShip ship = froudeScale(model, top.numberInRange("scale_ratio", 1e-3, 1e3),
                             top.numberInRange("density_kg_m3", 500.0, 2000.0));
  ship.name = name;
  ship.description = top.optionalString("description").value_or(name);
  ship.source = top.string("source") + " | scaled from: " + model.source;
  ship.status = top.optionalString("status").value_or(model.status);
  // A hull does not scale with the coefficients: the scaled ship links its own hull, or none.
  ship.seakeeping = readSeakeepingLink(top);
  return ship;
}

}  // namespace

MmgShip froudeScale(const MmgShip& source, double lambda, double targetDensity) {
  if (!(lambda > 0.0) || !(targetDensity > 0.0)) {
    throw InputError("Froude scaling needs a positive scale ratio and density");
  }
  MmgShip s = source;
  const double root = std::sqrt(lambda);
  s.lpp *= lambda;
  s.beam *= lambda;
  s.draft *= lambda;
  s.displacement *= lambda * lambda * lambda;
  s.mass = source.mass * lambda * lambda * lambda * targetDensity / source.density;
  s.density = targetDensity;
  s.xG *= lambda;
  s.yawRadiusOfGyration *= lambda;
  s.approachSpeed *= root;
  s.propeller.diameter *= lambda;
  s.rudder.area *= lambda * lambda;
  s.rudder.span *= lambda;
  s.rudder.rate /= root;  // time scales with sqrt(lambda); angles do not scale
  return s;
}

std::vector<std::string> builtInShipNames() {
  std::vector<std::string> names;
  std::error_code error;
  const auto directory = resourceDirectory() / "ships";
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    if (entry.path().extension() == ".json") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

MmgShip loadShipFile(const std::filesystem::path& file) {
  return readShipFile(file, 0);
}

MmgShip loadShip(const std::string& spec) {
  if (spec.empty()) {
    throw InputError("--ship: empty ship name");
  }
  const bool looksLikePath = spec.find('/') != std::string::npos ||
                             (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".json") == 0);
  if (looksLikePath) {
    return loadShipFile(spec);
  }
  const auto file = resourceDirectory() / "ships" / (spec + ".json");
  std::error_code error;
  if (!std::filesystem::exists(file, error)) {
    std::string known;
    for (const auto& name : builtInShipNames()) {
      known += (known.empty() ? "" : ", ") + name;
    }
    throw InputError("unknown ship '" + spec + "' (built-in ships: " + known +
                     "; or give the path of a ship file ending in .json)");
  }
  return loadShipFile(file);
}

}  // namespace helmwave::maneuvering
