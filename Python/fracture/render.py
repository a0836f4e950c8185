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


class FrameRenderer:
    """Off-screen pictures of simulation frames: fragments in colours, the crack faces dark,
    the obstacle grey, on a ground plane. One window, reused for every frame."""

    def __init__(self, camera, ground_height=0.0, size=(960, 720), ground_size=4.0):
        from vtkmodules.vtkCommonCore import vtkLookupTable
        from vtkmodules.vtkFiltersSources import vtkPlaneSource
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        self.surface = vtkDataSetSurfaceFilter()
        self.surface.SetInputData(vtkUnstructuredGrid())  # until the first frame: no pipeline error
        self.mapper = vtkPolyDataMapper()
        self.mapper.SetInputConnection(self.surface.GetOutputPort())
        self.mapper.SetScalarModeToUseCellFieldData()
        self.mapper.SelectColorArray("FragmentId")
        lut = vtkLookupTable()
        lut.SetNumberOfTableValues(12)
        lut.Build()
        palette = [(0.90, 0.62, 0.40), (0.40, 0.60, 0.85), (0.55, 0.80, 0.45), (0.85, 0.45, 0.50),
                   (0.75, 0.65, 0.90), (0.95, 0.85, 0.45), (0.45, 0.80, 0.80), (0.80, 0.55, 0.75),
                   (0.65, 0.75, 0.50), (0.95, 0.70, 0.60), (0.55, 0.55, 0.80), (0.70, 0.85, 0.65)]
        for i, rgb in enumerate(palette):
            lut.SetTableValue(i, *rgb, 1.0)
        lut.SetIndexedLookup(False)
        lut.SetTableRange(0, 11)
        self.mapper.SetLookupTable(lut)
        self.mapper.SetScalarRange(0, 11)
        self.body = vtkActor()
        self.body.SetMapper(self.mapper)
        self.crack_mapper = vtkPolyDataMapper()
        self.crack_mapper.ScalarVisibilityOff()
        # Crack faces coincide with the body's boundary faces: draw them just in front.
        self.crack_mapper.SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2)
        self.cracks = vtkActor()
        self.cracks.SetMapper(self.crack_mapper)
        self.cracks.GetProperty().SetColor(0.15, 0.1, 0.1)
        self.ball_mapper = vtkPolyDataMapper()
        self.ball_mapper.ScalarVisibilityOff()
        self.ball = vtkActor()
        self.ball.SetMapper(self.ball_mapper)
        self.ball.GetProperty().SetColor(0.55, 0.55, 0.6)
        self.ball.GetProperty().SetSpecular(0.4)
        plane = vtkPlaneSource()
        half = ground_size / 2
        fx, fy = camera.get("focal_point", (0, 0, 0))[:2]
        plane.SetOrigin(fx - half, fy - half, ground_height)
        plane.SetPoint1(fx + half, fy - half, ground_height)
        plane.SetPoint2(fx - half, fy + half, ground_height)
        ground_mapper = vtkPolyDataMapper()
        ground_mapper.SetInputConnection(plane.GetOutputPort())
        ground = vtkActor()
        ground.SetMapper(ground_mapper)
        ground.GetProperty().SetColor(0.85, 0.85, 0.8)
        ground.GetProperty().SetAmbient(0.55)  # seen at a grazing angle: keep it light
        ground.GetProperty().SetDiffuse(0.45)
        self.renderer = vtkRenderer()
        # Seen from below (the underside of a slab), the ground would hide everything.
        below = camera.get("position", (1, -1, 1))[2] < ground_height
        for actor in (self.body, self.cracks, self.ball) if below else (ground, self.body, self.cracks, self.ball):
            self.renderer.AddActor(actor)
        self.renderer.SetBackground(1, 1, 1)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.window.AddRenderer(self.renderer)
        cam = self.renderer.GetActiveCamera()
        cam.SetPosition(*camera.get("position", (1, -1, 1)))
        cam.SetFocalPoint(*camera.get("focal_point", (0, 0, 0)))
        cam.SetViewUp(*camera.get("view_up", (0, 0, 1)))
        self.renderer.ResetCameraClippingRange()

    def show(self, mesh, cracks, obstacle):
        """Render one frame (copies of the data are not needed: rendering happens now)."""
        self.surface.SetInputData(mesh)
        self.crack_mapper.SetInputData(cracks)
        self.ball_mapper.SetInputData(obstacle)
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        return self.window

    def close(self):
        self.window.Finalize()
