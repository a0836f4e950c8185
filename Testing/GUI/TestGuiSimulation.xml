<?xml version="1.0" ?>
<!-- Opened from the command line: gui_bowl.vtu (falling at 3 m/s). Brittle Fracture
     Simulation with its defaults through the menu, Apply, a side view, then the animation
     toolbar's Last Frame: the frame at the simulation's end time, from its TIME_STEPS. -->
<pqevents>
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="BrittleFractureSimulation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionNegativeY" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRLastFrame" command="activate" arguments="" />
</pqevents>
