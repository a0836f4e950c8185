#include "pqFractureGuiAbort.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"
#include "pqServerManagerModel.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkSMProxy.h"

#include <QApplication>
#include <QMouseEvent>
#include <QToolButton>
#include <QWidget>

#include <iostream>

namespace
{
void Say(const QString& message)
{
  std::cerr << "FractureGuiAbort: " << message.toStdString() << std::endl;
}
}

//-----------------------------------------------------------------------------
pqFractureGuiAbort::pqFractureGuiAbort(QObject* parent)
  : Superclass(parent)
{
}

//-----------------------------------------------------------------------------
pqFractureGuiAbort::~pqFractureGuiAbort() = default;

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onStartup()
{
  pqProgressManager* manager = pqApplicationCore::instance()->getProgressManager();
  QObject::connect(
    manager, &pqProgressManager::progressStartEvent, this, &pqFractureGuiAbort::onProgressStart);
  QObject::connect(
    manager, &pqProgressManager::progressEndEvent, this, &pqFractureGuiAbort::onProgressEnd);
  QObject::connect(manager, &pqProgressManager::progress, this, &pqFractureGuiAbort::onProgress);
  QObject::connect(manager, &pqProgressManager::abort, this, &pqFractureGuiAbort::onAbort);

  this->Filter = qEnvironmentVariable("FRACTURE_GUI_ABORT_FILTER");
  bool ok = false;
  const int percent = qEnvironmentVariableIntValue("FRACTURE_GUI_ABORT_AT_PERCENT", &ok);
  if (!this->Filter.isEmpty() && ok && percent > 0 && percent < 100)
  {
    this->AtPercent = percent;
    Say(QString("armed: the abort button is pressed when %1 reaches %2%")
          .arg(this->Filter)
          .arg(percent));
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onShutdown()
{
  if (this->Watched)
  {
    this->Watched->RemoveObserver(this->Observer);
  }
  if (this->AtPercent < 0)
  {
    return;
  }
  if (!this->Pressed)
  {
    Say(QString("ERROR: the abort button was never pressed (%1 never showed %2% or more)")
          .arg(this->Filter)
          .arg(this->AtPercent));
  }
  else if (this->Aborted == 0)
  {
    Say("ERROR: the abort button was pressed but no algorithm was told to stop");
  }
  else if (!this->ComputedAgain)
  {
    Say("the filter was aborted once and did not compute again");
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onProgressStart()
{
  // What ParaView 6.1 does for builtin sessions: the button is usable while progress runs.
  if (this->Depth++ == 0)
  {
    pqApplicationCore::instance()->getProgressManager()->setEnableAbort(true);
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onProgressEnd()
{
  if (this->Depth > 0 && --this->Depth == 0)
  {
    pqApplicationCore::instance()->getProgressManager()->setEnableAbort(false);
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onProgress(const QString& text, int percent)
{
  this->LastText = text;
  if (this->AtPercent < 0 || text != this->Filter || percent <= 0 || percent >= 100)
  {
    return;
  }
  if (!this->Pressed && percent >= this->AtPercent)
  {
    this->Pressed = true;
    Say(QString("pressing the abort button: %1 at %2%").arg(text).arg(percent));
    if (!this->PressAbortButton())
    {
      Say("ERROR: the abort button is missing or disabled");
    }
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::Watch(vtkAlgorithm* algorithm)
{
  if (this->AtPercent >= 0 && !this->Watched)
  {
    this->Watched = algorithm;
    this->Observer = algorithm->AddObserver(
      vtkCommand::ProgressEvent, this, &pqFractureGuiAbort::OnAlgorithmProgress);
  }
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::OnAlgorithmProgress(vtkObject* caller, unsigned long, void* data)
{
  // Every progress of the aborted algorithm, unthrottled, from the abort on. Serving a kept
  // frame reports only 0 and 1 (the executive's and the filter's last UpdateProgress);
  // anything in between is computation. The abort's own last report (the one that pressed
  // the button) has already been delivered when this observer is added.
  const double progress = *static_cast<double*>(data);
  if (progress > 0 && progress < 1 && !this->ComputedAgain)
  {
    this->ComputedAgain = true;
    Say(QString("ERROR: %1 computes again after the abort (progress %2) instead of serving "
                "the frames it kept")
          .arg(caller->GetClassName())
          .arg(progress));
  }
}

//-----------------------------------------------------------------------------
bool pqFractureGuiAbort::PressAbortButton()
{
  QToolButton* button = nullptr;
  for (QWidget* window : QApplication::topLevelWidgets())
  {
    if (auto* progress = window->findChild<pqProgressWidget*>())
    {
      button = progress->abortButton();
      break;
    }
  }
  if (!button || !button->isEnabled())
  {
    return false;
  }
  // As from the mouse: through the application's event filters (pqProgressManager lets
  // only the progress bar and its button through while busy) to the button, whose
  // pressed() signal reaches pqProgressManager::triggerAbort().
  const QPoint local = button->rect().center();
  const QPoint global = button->mapToGlobal(local);
  QMouseEvent press(
    QEvent::MouseButtonPress, local, global, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(button, &press);
  QMouseEvent release(
    QEvent::MouseButtonRelease, local, global, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(button, &release);
  return true;
}

//-----------------------------------------------------------------------------
void pqFractureGuiAbort::onAbort()
{
  // What pqProgressManager::triggerAbort() does in ParaView 6.1: stop the algorithm whose
  // progress is shown (5.11 only emits abort(), connected to nothing).
  const int n = this->AbortAlgorithms(this->LastText);
  this->Aborted += n;
  if (n == 0)
  {
    Say(QString("abort pressed, but no algorithm reports progress as '%1'").arg(this->LastText));
  }
}

//-----------------------------------------------------------------------------
int pqFractureGuiAbort::AbortAlgorithms(const QString& text)
{
  int n = 0;
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    // Builtin session only: the algorithm lives in this process.
    auto* algorithm = vtkAlgorithm::SafeDownCast(source->getProxy()->GetClientSideObject());
    if (!algorithm)
    {
      continue;
    }
    const QString name = algorithm->GetClassName();
    const char* progressText = algorithm->GetProgressText();
    if (name == "vtk" + text || name == text || (progressText && text == progressText))
    {
      Say(QString("abort: %1 (%2) told to stop").arg(source->getSMName()).arg(name));
      // As ParaView 6.1 (vtkPVProgressHandler): SetAbortExecute(1) would also Modified() the
      // algorithm, which a filter caching its results may take for a change of parameters.
      // The flag then stays set (VTK does not clear it; 6.1 clears it on the next Apply).
      algorithm->SetAbortExecuteAndUpdateTime();
      this->Watch(algorithm);
      ++n;
    }
  }
  return n;
}
