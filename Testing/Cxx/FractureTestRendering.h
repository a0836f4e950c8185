// What the image tests share: unsigned line glyphs along a direction field (principal
// directions and crack normals have no sign), and the comparison with the baseline.
#ifndef FractureTestRendering_h
#define FractureTestRendering_h

#include "vtkActor.h"
#include "vtkGlyph3D.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"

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

// vtkRegressionTestImage against the test's baseline (-V), interactive with -I.
inline int CompareWithBaseline(
  int argc, char* argv[], vtkRenderWindow* window, vtkRenderWindowInteractor* interactor)
{
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif
