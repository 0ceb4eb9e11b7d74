#include "core/coupling/table_coupling.hpp"

#include <cmath>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::coupling {

TableWaveLoads::TableWaveLoads(DriftTableInterpolator table, EarthWave wave, LoadScales scales)
    : table_(std::move(table)), wave_(wave), scales_(scales) {
  if (!(scales_.length > 0.0) || !(scales_.beam > 0.0) || !(scales_.density > 0.0)) {
    throw InputError("table coupling: ship length, beam and density must be > 0");
  }
  const auto& m = table_.metadata();
  auto check = [&](const char* name, double tabulated, double ship) {
    if (std::abs(tabulated - ship) > 0.005 * ship) {
      std::ostringstream message;
      message << "drift table (hull '" << m.hull << "'): " << name << " " << tabulated
              << " m differs from the ship's " << ship
              << " m by more than 0.5 %: a table of another ship or scale";
      throw InputError(message.str());
    }
  };
  check("length_m", m.length, scales_.length);
  check("beam_m", m.beam, scales_.beam);
  const double zeta2 = wave_.amplitude * wave_.amplitude;
  momentScale_ = scales_.density * kGravity * zeta2 * scales_.beam * scales_.beam;
  forceScale_ = momentScale_ / scales_.length;
}

DriftTableQuery TableWaveLoads::query(const maneuvering::BodyFrameState& state) const {
  DriftTableQuery q;
  q.speed = std::hypot(state.u, state.v);
  q.heading = relativeHeading(wave_, state.psi);
  q.waveLength = wave_.waveLength;
  q.driftAngle = driftAngle(state);
  q.yawRate = state.r;
  return q;
}

maneuvering::BodyFrameLoads TableWaveLoads::operator()(const maneuvering::BodyFrameState& state) const {
  const DriftCoefficients c = table_.at(query(state));
  return {forceScale_ * c.cxw, forceScale_ * c.cyw, momentScale_ * c.cnw};
}

maneuvering::ExternalLoadFunction externalLoadFunction(const TableWaveLoads& loads) {
  return [&loads](const maneuvering::BodyFrameState& state) { return loads(state); };
}

}  // namespace helmwave::coupling
