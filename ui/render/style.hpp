#pragma once
/// @file style.hpp
/// @brief The one visual style of every Helmwave figure and 3D view: colours, colour maps, fonts, text
/// sizes, line widths, and how a quantity is labelled ("Pressure p [Pa]"). Scenes never pick a colour or a
/// font themselves; they ask here, so the GUI, the CLI figures and the screenshots look the same.

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkAxis;
class vtkChartXY;
class vtkLookupTable;
class vtkPen;
class vtkScalarBarActor;
class vtkTextActor;
class vtkTextProperty;

namespace helmwave::render::style {

/// Linear RGB colour, components 0..1.
using Color = std::array<double, 3>;

/// Figure background (white: figures go into reports).
inline constexpr Color kBackground{{1.0, 1.0, 1.0}};
/// Text, axes and tick labels.
inline constexpr Color kText{{0.10, 0.10, 0.12}};
/// Chart grid lines.
inline constexpr Color kGrid{{0.86, 0.86, 0.88}};
/// Hull surface when no field is shown.
inline constexpr Color kHullSurface{{0.78, 0.80, 0.84}};
/// Panel edges.
inline constexpr Color kPanelEdges{{0.18, 0.20, 0.26}};
/// Calm waterline.
inline constexpr Color kWaterline{{0.00, 0.35, 0.80}};
/// Defects of a mesh file (holes, non-manifold edges, waterline gaps) marked on it.
inline constexpr Color kDefect{{0.85, 0.05, 0.05}};

/// Data series colours in order of use: the Okabe-Ito palette, distinguishable with colour-blindness and in
/// grey-scale print. Index with seriesColor(i).
Color seriesColor(int index);

/// Font family of all text (VTK's embedded Arial: identical glyphs on every machine).
int fontFamily();

/// Text roles, sized relative to the figure (see fontSize).
enum class TextRole { Title, AxisTitle, TickLabel, Legend, Annotation };

/// Font size [px] of a text role in a figure of the given height [px]: sizes are designed for 800 px and
/// scaled linearly (never below 10 px), so a 1600x1200 figure is the 800x600 one at twice the resolution.
int fontSize(TextRole role, int figureHeight);

/// Line width [px] of data series in a figure of the given height [px] (2 px at 800 px, at least 1 px).
float lineWidth(int figureHeight);

/// Applies the style's family, colour and size for role to a text property.
void applyTextStyle(vtkTextProperty* property, TextRole role, int figureHeight);

/// Colour maps. Sequential for magnitudes (area, depth, quality); Diverging, centred on zero, for signed
/// quantities (pressure, wave elevation, m-terms).
enum class ColorMap {
  Sequential,  ///< perceptually uniform dark blue -> green -> yellow (viridis-like)
  Diverging    ///< blue -> light grey -> red (Moreland's cool-warm)
};

/// A 256-entry lookup table of the colour map over [minimum, maximum] (must differ; equal values are
/// widened by a small amount so a constant field still maps to one colour). Values outside are clamped.
vtkSmartPointer<vtkLookupTable> makeLookupTable(ColorMap map, double minimum, double maximum);

/// A colour range widened to round numbers for the scalar bar labels.
struct NiceRange {
  double minimum = 0.0;
  double maximum = 1.0;
  int labelCount = 5;  ///< labels at minimum, minimum + step, ..., maximum
};

/// [minimum, maximum] widened outward to multiples of a 1-2-2.5-5 step giving 3 to 7 labels. A range that
/// already has fixed ends (exact = true) is kept and gets 5 labels.
NiceRange niceRange(double minimum, double maximum, bool exact);

/// A scalar bar with its title, for a strip renderer below a scene.
struct ScalarBarActors {
  vtkSmartPointer<vtkScalarBarActor> bar;  ///< horizontal bar with 5 tick labels below it
  vtkSmartPointer<vtkTextActor> title;     ///< centred above the bar
};

/// The style's horizontal scalar bar for lut titled label (e.g. quantityLabel("Pressure", "p", "Pa")), laid
/// out to fill a strip viewport (full width, about 1/6 of a figureHeight-pixel-high figure). VTK's own title
/// placement overlaps the labels at small sizes, so the title is a separate text actor.
ScalarBarActors makeScalarBar(vtkLookupTable* lut, const std::string& label, int figureHeight,
                              int labelCount = 5);

/// "Name symbol [unit]" (e.g. "Surge speed u [m/s]"); the symbol and unit may be empty ("[-]" is written
/// for dimensionless quantities by passing unit "-").
std::string quantityLabel(const std::string& name, const std::string& symbol, const std::string& unit);

/// Styles a chart's axis: title, fonts, tick labels, grid, colours.
void styleAxis(vtkAxis* axis, const std::string& title, int figureHeight);

/// Styles a chart: white background, legend font and frame, axis titles.
void styleChart(vtkChartXY* chart, const std::string& xTitle, const std::string& yTitle, int figureHeight);

/// Styles the pen of data series number index.
void styleSeriesPen(vtkPen* pen, int index, int figureHeight);

}  // namespace helmwave::render::style
