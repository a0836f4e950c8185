// Test only (TestGuiAbort.xml): the abort button of ParaView 5.11's progress bar, pressed
// while a filter runs.
//
// ParaView 5.11 cannot do this by itself, nor can an XML test script:
// * the button is never enabled: pqProgressWidget creates it disabled and only
//   pqProgressManager::setEnableAbort() enables it, which nothing in 5.11 calls;
// * pressing it only emits pqProgressManager::abort(), which nothing in 5.11 connects to, so
//   no vtkAlgorithm is ever told to stop (ParaView 6.1 added both, for builtin sessions);
// * the filter runs in the GUI thread and no Qt event is processed during it (the
//   processEvents() in pqProgressManager::setProgress is commented out), so QtTesting,
//   which plays the script's next event only after the current one (e.g. Last Frame)
//   returns, cannot click anything mid-run. (6.1 processes events during progress, but not
//   while a test script plays; its own abort test presses from a plugin, as here.)
//
// This plugin fills those gaps as ParaView 6.1 does: while progress is shown it enables the
// button, and it connects pqProgressManager::abort() to SetAbortExecuteAndUpdateTime() on
// the algorithm whose progress is shown. Armed by the environment, it presses the button
// once (a mouse press and release sent to it) from inside the progress callback, the only
// code that runs mid-filter:
//   FRACTURE_GUI_ABORT_FILTER      the progress text of the filter (its class without vtk)
//   FRACTURE_GUI_ABORT_AT_PERCENT  the first percentage, 1..99, at which to press
// Armed, it also checks the aftermath and prints "FractureGuiAbort: ERROR ..." (which the
// test matches) when the button was never pressed, no algorithm was told to stop, or the
// aborted algorithm reports progress strictly between 0 and 1 again (it computes instead of
// serving the frames it kept).
#ifndef pqFractureGuiAbort_h
#define pqFractureGuiAbort_h

#include <QObject>
#include <QString>

#include "vtkWeakPointer.h"

class vtkAlgorithm;
class vtkObject;

class pqFractureGuiAbort : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqFractureGuiAbort(QObject* parent = nullptr);
  ~pqFractureGuiAbort() override;

  void onStartup();
  void onShutdown();

private Q_SLOTS:
  void onProgressStart();
  void onProgressEnd();
  void onProgress(const QString& text, int percent);
  void onAbort();

private:
  bool PressAbortButton();
  int AbortAlgorithms(const QString& text);
  void Watch(vtkAlgorithm* algorithm);
  void OnAlgorithmProgress(vtkObject* caller, unsigned long event, void* data);

  QString Filter;
  int AtPercent = -1;
  int Depth = 0;
  QString LastText;
  bool Pressed = false;
  int Aborted = 0;
  bool ComputedAgain = false;
  vtkWeakPointer<vtkAlgorithm> Watched;
  unsigned long Observer = 0;

  Q_DISABLE_COPY(pqFractureGuiAbort)
};

#endif
