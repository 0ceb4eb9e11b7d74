#include "ui/render/image_io.hpp"

#include <vtkImageDifference.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"
#include "ui/render/render_error.hpp"

namespace helmwave::render {
namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g %%", 100.0 * fraction);
  return text;
}

std::string sizeText(const int dimensions[3]) {
  return std::to_string(dimensions[0]) + "x" + std::to_string(dimensions[1]);
}

bool isRgbBytes(vtkImageData* image) {
  return image != nullptr && image->GetScalarType() == VTK_UNSIGNED_CHAR &&
         image->GetNumberOfScalarComponents() == 3;
}

}  // namespace

vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window) {
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  int dimensions[3];
  image->GetDimensions(dimensions);
  const int* size = window->GetSize();
  if (!isRgbBytes(image) || dimensions[0] != size[0] || dimensions[1] != size[1]) {
    throw RenderError("could not read back the rendered " + std::to_string(size[0]) + "x" +
                      std::to_string(size[1]) + " image from the OpenGL framebuffer");
  }
  return image;
}

void writePng(vtkImageData* image, const std::filesystem::path& path) {
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfValues() == 0) {
    throw RenderError("PNG encoding failed for " + path.string());
  }
  writeFileAtomically(path, [bytes](std::ostream& stream) {
    stream.write(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                 static_cast<std::streamsize>(bytes->GetNumberOfValues()));
  });
}

vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw FileError("cannot read " + path.string() + ": no such file");
  }
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  if (reader->CanReadFile(path.string().c_str()) == 0) {
    throw FileError("cannot read " + path.string() + ": not a PNG file");
  }
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* read = reader->GetOutput();
  if (read == nullptr || read->GetScalarType() != VTK_UNSIGNED_CHAR ||
      read->GetNumberOfScalarComponents() < 3) {
    throw FileError("cannot read " + path.string() + ": expected an 8-bit RGB or RGBA PNG");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(read->GetDimensions());
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const int components = read->GetNumberOfScalarComponents();
  const vtkIdType pixels = read->GetNumberOfPoints();
  const auto* source = static_cast<const unsigned char*>(read->GetScalarPointer());
  auto* target = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType pixel = 0; pixel < pixels; ++pixel) {
    for (int channel = 0; channel < 3; ++channel) {
      target[3 * pixel + channel] = source[components * pixel + channel];
    }
  }
  return image;
}

ImageComparison compareImages(vtkImageData* actual, vtkImageData* baseline, double tolerance) {
  ImageComparison result;
  if (!isRgbBytes(actual) || !isRgbBytes(baseline)) {
    throw RenderError("image comparison needs two RGB 8-bit images");
  }
  int actualSize[3];
  int baselineSize[3];
  actual->GetDimensions(actualSize);
  baseline->GetDimensions(baselineSize);
  if (actualSize[0] != baselineSize[0] || actualSize[1] != baselineSize[1]) {
    result.summary =
        "size " + sizeText(actualSize) + " differs from the baseline's " + sizeText(baselineSize);
    return result;
  }
  result.sameSize = true;

  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputData(actual);
  difference->SetImageData(baseline);
  difference->SetThreshold(kPixelChannelThreshold);
  difference->AllowShiftOn();
  difference->AveragingOn();
  difference->Update();
  vtkImageData* thresholded = difference->GetOutput();

  const vtkIdType pixels = thresholded->GetNumberOfPoints();
  const auto* delta = static_cast<const unsigned char*>(thresholded->GetScalarPointer());
  const auto* reference = static_cast<const unsigned char*>(baseline->GetScalarPointer());
  auto picture = vtkSmartPointer<vtkImageData>::New();
  picture->SetDimensions(baselineSize);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(picture->GetScalarPointer());
  vtkIdType differing = 0;
  double errorSum = 0.0;
  for (vtkIdType pixel = 0; pixel < pixels; ++pixel) {
    const int excess = delta[3 * pixel] + delta[3 * pixel + 1] + delta[3 * pixel + 2];
    errorSum += excess / (3.0 * 255.0);
    if (excess > 0) {
      ++differing;
      out[3 * pixel] = 255;
      out[3 * pixel + 1] = 0;
      out[3 * pixel + 2] = 0;
    } else {
      const int grey = (reference[3 * pixel] + reference[3 * pixel + 1] + reference[3 * pixel + 2]) / 3;
      const auto faded = static_cast<unsigned char>(255 - (255 - grey) / 3);
      out[3 * pixel] = faded;
      out[3 * pixel + 1] = faded;
      out[3 * pixel + 2] = faded;
    }
  }
  result.differingPixelFraction =
      pixels > 0 ? static_cast<double>(differing) / static_cast<double>(pixels) : 0.0;
  result.meanError = pixels > 0 ? errorSum / static_cast<double>(pixels) : 0.0;
  result.withinTolerance = result.differingPixelFraction <= tolerance;
  result.differenceImage = picture;
  result.summary = percent(result.differingPixelFraction) + " of pixels differ (tolerance " +
                   percent(tolerance) + ", channel threshold " + std::to_string(kPixelChannelThreshold) +
                   "/255)";
  return result;
}

void createFigureDirectory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw FileError("cannot create figure directory " + directory.string() +
                    (error ? ": " + error.message() : std::string(": a file of that name exists")));
  }
}

}  // namespace helmwave::render
