#include "core/mesh/builtin_hulls.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/mesh/clipping.hpp"
#include "core/mesh/hull_shapes.hpp"

namespace helmwave::mesh {
namespace {

using Generator = std::function<detail::ClosedShape(const ParameterSpec&, const HullMeshOptions&)>;

const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> table{{"box", detail::makeBox},
                                                      {"cylinder", detail::makeCylinder},
                                                      {"hemisphere", detail::makeHemisphere},
                                                      {"s175", detail::makeS175},
                                                      {"sphere", detail::makeSphere},
                                                      {"spheroid", detail::makeSpheroid},
                                                      {"wigley", detail::makeWigley}};
  return table;
}

std::string formatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string joinedNames() {
  std::string text;
  for (const std::string& name : builtinHullNames()) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

}  // namespace

namespace detail {

int targetPanelCount(const HullMeshOptions& options, int fallback, const std::string& hull) {
  if (!options.targetPanels) {
    return fallback;
  }
  const int panels = *options.targetPanels;
  if (panels < 4 || panels > 1000000) {
    throw InputError("hull '" + hull + "': panel count " + std::to_string(panels) +
                     " is out of range (4 to 1000000)");
  }
  return panels;
}

double resolveDraft(const HullMeshOptions& options, double fallback, double maximum, const std::string& hull,
                    bool maximumInclusive) {
  const double draft = options.draft.value_or(fallback);
  const bool tooDeep = maximumInclusive ? draft > maximum * (1.0 + 1e-12) : draft >= maximum;
  if (!std::isfinite(draft) || !(draft > 0.0) || tooDeep) {
    throw InputError("hull '" + hull + "': draft " + formatNumber(draft) + " m is out of range (0 to " +
                     formatNumber(maximum) + " m" + (maximumInclusive ? " inclusive" : "") + ")");
  }
  return draft;
}

}  // namespace detail

bool isBuiltinHullName(const std::string& name) {
  return generators().count(name) != 0;
}

std::vector<std::string> builtinHullNames() {
  std::vector<std::string> names;
  for (const auto& entry : generators()) {
    names.push_back(entry.first);
  }
  return names;
}

std::string builtinHullSpecHelp() {
  return "Hull SPEC: a mesh file (.stl .obj .ply .off .gdf .dat .vtp) or a built-in hull "
         "name[:key=value,...]:\n"
         "  s175                         S-175 container ship from ShipX offsets (Lpp 175 m, B 25.4 m, "
         "design\n"
         "                               draft 9.5 m, deck 11 m; --draft 1 to 11 m); s175:smooth=1 for "
         "smooth\n"
         "                               (monotone cubic) sections instead of ShipX's polygonal ones\n"
         "  wigley:L=3,B=0.3,T=0.1875,alpha=0\n"
         "                               Journee's Wigley form (alpha=0: Wigley III/IV, 1: Wigley I); deck "
         "at +T\n"
         "  sphere:r=1                   closed sphere, centred at the origin, fully submerged (no "
         "waterline);\n"
         "                               with --draft it floats with its bottom at -draft\n"
         "  hemisphere:r=1,grading=0.75  floating hemisphere, centre on the waterline (draft r, at most r);\n"
         "                               grading in [0, 1] clusters the rows toward the waterline (0\n"
         "                               uniform, 1 half-sine; docs/seakeeping-hemisphere.md)\n"
         "  spheroid:a=5,b=1             prolate spheroid, axis along x on the waterline (draft b)\n"
         "  cylinder:r=1,draft=2,grading=1\n"
         "                               vertical surface-piercing cylinder, height 2*draft; grading in\n"
         "                               [0, 1] clusters the rows toward the keel and the waterline (0\n"
         "                               uniform, 1 full cosine; docs/drift.md)\n"
         "  box:L=10,B=4,T=2             rectangular barge, depth 2*T\n"
         "Defaults are the values shown. --panels sets the target wetted panel count (defaults: s175 2000,\n"
         "wigley 1000, hemisphere 1200, cylinder 2400, sphere 800, box/spheroid 600); --trim is positive "
         "bow\n"
         "down, about midship on the waterline.";
}

BuiltinHull makeBuiltinHull(const ParameterSpec& spec, const HullMeshOptions& options) {
  const auto found = generators().find(spec.name());
  if (found == generators().end()) {
    throw InputError("unknown hull '" + spec.name() + "' (built-in hulls: " + joinedNames() +
                     "; or give a mesh file path)");
  }
  detail::ClosedShape shape = found->second(spec, options);
  BuiltinHull hull;
  hull.description = shape.description;
  hull.length = shape.length;
  hull.beam = shape.beam;
  hull.draft = shape.draft;
  if (options.trimDegrees != 0.0) {
    hull.description += ", trim " + formatNumber(options.trimDegrees) + " deg";
  }
  hull.closedHull = options.trimDegrees != 0.0 ? positionHull(shape.closedHull, 0.0, options.trimDegrees)
                                               : std::move(shape.closedHull);
  if (shape.submerged) {
    hull.wetted.mesh = hull.closedHull;  // unbounded-fluid body: no waterline
  } else {
    hull.wetted = clipAtWaterline(hull.closedHull);
  }
  return hull;
}

}  // namespace helmwave::mesh
