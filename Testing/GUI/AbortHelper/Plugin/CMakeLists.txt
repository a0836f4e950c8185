paraview_plugin_add_auto_start(
  CLASS_NAME pqFractureGuiAbort
  STARTUP onStartup
  SHUTDOWN onShutdown
  INTERFACES _interfaces
  SOURCES _sources)
paraview_add_plugin(FractureGuiAbort
  REQUIRED_ON_CLIENT
  VERSION "1.0"
  UI_INTERFACES ${_interfaces}
  SOURCES pqFractureGuiAbort.cxx pqFractureGuiAbort.h ${_sources})
target_link_libraries(FractureGuiAbort PRIVATE ParaView::pqComponents ParaView::pqWidgets
  ParaView::RemotingServerManager)
