"""Pictures of tet meshes for the command line: whole tets clipped away to show the inside."""
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back end)


def render_clipped_mesh(grid, png_path, size=(800, 600), colour=(0.85, 0.62, 0.42)):
    """Write a PNG of `grid` with the tets on the +y side of its centre removed.

    Needs an X display (run under ``xvfb-run -a`` on a headless machine).
    """
    bounds = grid.GetBounds()
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    plane = vtkPlane()
    plane.SetOrigin(centre)
    plane.SetNormal(0, 1, 0)
    clip = vtkExtractGeometry()
    clip.SetInputData(grid)
    clip.SetImplicitFunction(plane)
    clip.ExtractInsideOn()
    clip.ExtractBoundaryCellsOn()
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(clip.GetOutputPort())

    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.25, 0.15, 0.1)

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1, 1, 1)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    diag = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0] + 0.6 * diag, centre[1] + 1.6 * diag, centre[2] + 1.1 * diag)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    window.Render()
    write_png(window, png_path)
    window.Finalize()


def write_png(window, png_path):
    """Write what `window` shows to a PNG file."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(str(png_path))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
