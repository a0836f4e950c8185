<?xml version="1.0" ?>
<!-- Opened from the command line: gui_bowl.vtu. Brittle Fracture Simulation through the menu
     with a long EndTime (10 s: 2001 frames, minutes to compute), Apply (frame 0 only), a side
     view, then the animation toolbar's Last Frame, which runs the simulation towards t = 10 s.
     During that run the abort button of the status bar's progress bar is pressed at 1 %
     (t >= 0.1 s, past frame 20) by the test plugin FractureGuiAbort: ParaView 5.11 never
     enables that button nor wires it to the filter, and processes no Qt event while a filter
     runs, so this script's next event plays only after Last Frame returns (see
     AbortHelper/Plugin/pqFractureGuiAbort.h). The filter stops, keeping its frames, and Last
     Frame returns within seconds instead of minutes.
     Then the GUI is used again: the progress bar is idle (empty text, abort disabled) and the
     time toolbar still offers all 2001 frames; frame 16 (t = 0.08 s, computed before the
     abort) is shown from the filter's cache (the plugin fails the test if the filter computes
     again), as Surface With Edges, with an Annotate Time Filter added through the menu (the
     time of the frame the filter gave) and the input shown again through the pipeline
     browser's eye, at rest below the risen frame; Reset Camera frames both. -->
<pqevents>
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/statusbar/1pqProgressWidget0/AbortButton" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="BrittleFractureSimulation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/EndTime/DoubleLineEdit0" command="set_string" arguments="10" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionNegativeY" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRLastFrame" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/statusbar/1pqProgressWidget0/AbortButton" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/statusbar/1pqProgressWidget0/ProgressBar" property="text" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="maximum" arguments="2000" />
  <pqevent object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" command="set_int" arguments="16" />
  <pqevent object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" command="key" arguments="16777220" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Surface With Edges" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="TimeToTextConvertor" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,9,8,/0:0/0:1" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,9,8,/0:0/0:1" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionResetCamera" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="16" />
</pqevents>
