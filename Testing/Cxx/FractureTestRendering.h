// What the image tests share: unsigned line glyphs along a direction field (principal
// directions and crack normals have no sign), and the comparison with the baseline: VTK's
// regression test, then a tight one that sees colour.
#ifndef FractureTestRendering_h
#define FractureTestRendering_h

#include "vtkActor.h"
#include "vtkGlyph3D.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>

namespace fracture_test
{
// Black line segments of `length` centred on the seeds, along their point vectors.
inline vtkSmartPointer<vtkActor> LineGlyphs(vtkPolyData* seeds, double length, double width)
{
  vtkNew<vtkLineSource> line;
  line->SetPoint1(-0.5, 0, 0);
  line->SetPoint2(0.5, 0, 0);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(seeds);
  glyphs->SetSourceConnection(line->GetOutputPort());
  glyphs->SetVectorModeToUseVector();
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(length);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0, 0, 0);
  actor->GetProperty()->SetLineWidth(width);
  return actor;
}

// The colour check VTK's comparison lacks. vtkRegressionTestImage (vtkImageDifference with
// a per-channel threshold of 105 and 3x3 averaging) passes a picture darkened by 20 %, a
// colour map shifted by 12 % of its range, and red and blue swapped. Here the same two
// images are compared without averaging: a channel may differ by at most TightThreshold
// levels (of 255) before it counts, and vtkImageDifference's thresholded error (the sum
// over pixels of the excess over the threshold in R, G and B, divided by 3 * 255) must stay
// under TightBound, a few pixels' worth of wrong colour. Each pixel may still match a pixel
// up to two away (AllowShift, as in VTK's own check): a recoloured region matches none
// there, but an edge that moved by a fraction of a pixel does (the glass scene's ball,
// 40 um lower after a contact change, moved 60 silhouette pixels: 3.3 without the shift,
// 1.0 with it; the corrupted baselines give 240 to 95,000). Geometry is the numeric
// assertions' and VTK's check's to guard. Rendering here is deterministic (Mesa llvmpipe
// under Xvfb): the C++ tests' pictures reproduce their baselines exactly (0).
const int TightThreshold = 8;
const double TightBound = 5.0;

struct TightResult
{
  double ThresholdedError = -1.0; // vtkImageDifference's, as above
  double Error = -1.0;            // the same without the threshold
  vtkIdType PixelsOver = 0;       // pixels where some channel differs by more than the threshold
  std::string Message;            // why no comparison was made ("" when it was)
};

// `image` against the PNG `baseline`, as above; with `diffPath` set, the thresholded
// difference image (amplified to be visible) is written there when the check fails.
inline TightResult CompareTightly(
  vtkImageData* image, const std::string& baseline, const std::string& diffPath = "")
{
  TightResult result;
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baseline.c_str()))
  {
    result.Message = "cannot read the baseline " + baseline;
    return result;
  }
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* expected = reader->GetOutput();
  int a[3], b[3];
  image->GetDimensions(a);
  expected->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || image->GetNumberOfScalarComponents() != 3 ||
    expected->GetNumberOfScalarComponents() != 3)
  {
    result.Message = "the picture and the baseline differ in size or are not RGB";
    return result;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(image);
  difference->SetImageData(expected);
  difference->SetThreshold(TightThreshold);
  difference->AllowShiftOn();
  difference->AveragingOff();
  difference->Update();
  result.ThresholdedError = difference->GetThresholdedError();
  result.Error = difference->GetError();
  vtkImageData* out = difference->GetOutput();
  auto* p = static_cast<unsigned char*>(out->GetScalarPointer());
  const vtkIdType n = out->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (p[3 * i] || p[3 * i + 1] || p[3 * i + 2])
    {
      ++result.PixelsOver;
    }
  }
  if (!diffPath.empty() && result.ThresholdedError > TightBound)
  {
    for (vtkIdType i = 0; i < 3 * n; ++i)
    {
      p[i] = p[i] ? static_cast<unsigned char>(std::min(255, 64 + 4 * p[i])) : 0;
    }
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(diffPath.c_str());
    writer->SetInputData(out);
    writer->Write();
  }
  return result;
}

// The argument after `flag` in argv, "" without one.
inline std::string Argument(int argc, char* argv[], const char* flag)
{
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], flag) == 0)
    {
      return argv[i + 1];
    }
  }
  return "";
}

// vtkRegressionTestImage against the test's baseline (-V), interactive with -I; then the
// tight comparison of the same window with the same baseline (its difference image goes to
// <-T>/<baseline name>.tight.diff.png when it fails).
inline int CompareWithBaseline(
  int argc, char* argv[], vtkRenderWindow* window, vtkRenderWindowInteractor* interactor)
{
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  // The tight comparison runs whatever the first one found, so that both are reported.
  const bool regressionFailed = result == vtkRegressionTester::FAILED;
  const std::string baseline = Argument(argc, argv, "-V");
  const std::string temp = Argument(argc, argv, "-T");
  if (baseline.empty())
  {
    std::cerr << "ERROR: no baseline (-V) for the tight image comparison\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  std::string name = baseline.substr(baseline.find_last_of('/') + 1);
  name = name.substr(0, name.rfind(".png"));
  const std::string diffPath = temp.empty() ? "" : temp + "/" + name + ".tight.diff.png";
  const TightResult tight = CompareTightly(grab->GetOutput(), baseline, diffPath);
  if (!tight.Message.empty())
  {
    std::cerr << "ERROR: tight image comparison: " << tight.Message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "tight image comparison (per channel > " << TightThreshold
            << ", shift allowed, no averaging): thresholded error " << tight.ThresholdedError
            << " (bound " << TightBound << "), " << tight.PixelsOver << " pixels over, error "
            << tight.Error << "\n";
  if (tight.ThresholdedError > TightBound)
  {
    std::cerr << "ERROR: the picture's colours differ from the baseline's (see " << diffPath
              << ")\n";
    return EXIT_FAILURE;
  }
  return regressionFailed ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif
