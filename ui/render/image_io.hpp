#pragma once
/// @file image_io.hpp
/// @brief Reading back a rendered window, PNG export (atomic), and comparison of an image with a baseline.

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>

namespace helmwave::render {

/// The one tolerance of every image comparison (regression tests, docs/rendering.md): the largest fraction
/// of pixels allowed to differ from the baseline. A pixel differs when, even after allowing a shift of one
/// pixel in any direction and a 3x3 average (vtkImageDifference's AllowShift and Averaging), one of its
/// colour channels is off by more than kPixelChannelThreshold levels of 255.
inline constexpr double kImageTolerance = 0.002;
/// Per-channel difference [levels of 255] below which vtkImageDifference counts a pixel as equal.
inline constexpr int kPixelChannelThreshold = 16;

/// Renders window and reads its pixels back as an RGB image (unsigned char, 3 components, origin lower
/// left). Throws RenderError when the framebuffer cannot be read.
vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window);

/// Writes image (RGB or RGBA unsigned char) as PNG, atomically: the file is complete or absent. Throws
/// FileError naming path when the directory is missing or unwritable.
void writePng(vtkImageData* image, const std::filesystem::path& path);

/// Creates directory (and its parents) for figure files when missing. Throws FileError naming it when it
/// cannot be created or a file of that name exists.
void createFigureDirectory(const std::filesystem::path& directory);

/// Reads a PNG as RGB unsigned char. Throws FileError naming path when it is missing or not a PNG.
vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& path);

/// Result of compareImages.
struct ImageComparison {
  bool sameSize = false;                ///< false: the sizes differ and nothing else was compared
  double differingPixelFraction = 1.0;  ///< pixels beyond the threshold / all pixels [-]
  double meanError = 1.0;               ///< vtkImageDifference's per-pixel error, averaged [-] (0..1)
  bool withinTolerance = false;         ///< differingPixelFraction <= tolerance (and sameSize)
  /// A picture for a person: the baseline in faded grey with the differing pixels in red.
  vtkSmartPointer<vtkImageData> differenceImage;
  /// One line, e.g. "0.013 % of pixels differ (tolerance 0.2 %)" or "size 400x300 vs baseline 200x100".
  std::string summary;
};

/// Compares actual with baseline (both RGB unsigned char) by kPixelChannelThreshold and tolerance.
ImageComparison compareImages(vtkImageData* actual, vtkImageData* baseline,
                              double tolerance = kImageTolerance);

}  // namespace helmwave::render
