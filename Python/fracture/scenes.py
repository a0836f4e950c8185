"""The paper's scenes (O'Brien & Hodgins 1999, Table 1), runnable by name.

Each scene gives its geometry (a bundled surface from `surfaces`, moved into place), the mesh
size (TetGen's largest tet volume), the material as printed in Table 1 (lambda, mu, phi,
psi, rho, tau in SI units) and the run (obstacle, fixed nodes, end time, frames, camera).
Table 1's constants act as printed on the Green strain and its rate: the paper's nodal force
(eq. 27) carries a factor 1/2 that undoes its strain convention (F^T F - I), so its forces are
the standard St. Venant-Kirchhoff ones with lambda and mu as printed.
"""
from dataclasses import dataclass, field
from typing import Callable, Optional, Tuple


@dataclass
class Scene:
    name: str
    description: str
    surface: Callable            # returns the closed vtkPolyData, in place
    max_volume: float            # TetGen's largest tet (m^3)
    lam: float                   # Table 1, paper convention
    mu: float
    phi: float
    psi: float
    rho: float
    tau: float
    end_time: float              # simulated seconds
    frame_interval: float
    paper_minutes_per_second: float
    ball: Optional[dict] = None  # center, radius, mass, velocity
    fixed_below: Optional[float] = None  # fix nodes at or below this height
    fixed_rim: Optional[float] = None    # fix nodes within this distance of the xy border
    ground_height: float = 0.0
    initial_velocity: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    camera: dict = field(default_factory=dict)  # position, focal point, view up
    views: dict = field(default_factory=dict)   # more pictures of the last frame: name -> camera
    # A piece whose centre lies beyond this y at the end is knocked out (summary.json counts
    # those of at least 1 % and those of them on the ground).
    knocked_out_beyond: Optional[float] = None


def _moved(surface, dx=0.0, dy=0.0, dz=0.0):
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
    transform = vtkTransform()
    transform.Translate(dx, dy, dz)
    move = vtkTransformFilter()
    move.SetTransform(transform)
    move.SetInputData(surface)
    move.Update()
    return move.GetOutput()


def _glass():
    from .surfaces import glass_slab
    # A 60 x 60 x 9 cm glass slab held at its rim, 30 cm above the ground, centred on z;
    # three tets through its thickness within 15 cm of the impact, coarser towards the rim.
    # Table 1's toughness is a force, so the stress a mesh breaks at grows as its tets shrink
    # (about tau / h^2): tets of 3 cm crack at a few per cent of strain, as the paper's glass
    # does, and three of them make a 9 cm slab (README, "The glass slab").
    return _moved(glass_slab(size=(0.6, 0.6), thickness=0.09, fine=(0.32, 0.31, 0.03, 0.15)),
                  -0.3, -0.3, 0.3)


def _wall():
    from .surfaces import wall_on_ground
    return wall_on_ground()


def _bowl():
    from .surfaces import bowl
    # The bowl's foot 2 mm above the ground.
    return _moved(bowl(), 0.0, 0.0, 0.002)


# The bowls land at 8 m/s (a 3.3 m drop): at 5 m/s only the weakest broke (bowls 1-3 whole,
# 0, 0 and 8 fracture events); at 8 m/s the strongest gets a few cracks and each weaker one
# breaks into more pieces (Fig. 11; Documentation/vtkBrittleFractureSimulation.md, "The bowls").
BOWL_DROP_SPEED = 8.0


GLASS = dict(lam=1.04e8, mu=1.04e8, phi=0.0, psi=6760.0, rho=2588.0, tau=10140.0)
ADOBE = dict(lam=6.03e8, mu=1.21e8, phi=3015.0, psi=6030.0, rho=2309.0, tau=6030.0)
ADOBE_HEAVY = dict(lam=0.0, mu=1.81e8, phi=0.0, psi=18090.0, rho=2309.0, tau=6030.0)
BOWL = dict(lam=2.65e6, mu=3.97e6, phi=264.0, psi=397.0, rho=1013.0)

WALL_CAMERA = dict(position=(4.0, -4.5, 2.2), focal_point=(1.0, 0.0, 0.5), view_up=(0, 0, 1))
BOWL_CAMERA = dict(position=(0.35, -0.45, 0.35), focal_point=(0.0, 0.0, 0.04), view_up=(0, 0, 1))

def _wall_scene(name, description, material, ball_mass, paper_minutes, end_time):
    """The wall standing on its ground slab (fixed), a ball swung into it at mid-height."""
    return Scene(name, description, _wall, max_volume=4e-3, **material, end_time=end_time,
                 frame_interval=0.01, paper_minutes_per_second=paper_minutes,
                 ball=dict(center=(1.0, -0.36, 0.7), radius=0.25, mass=ball_mass,
                           velocity=(0.0, 10.0, 0.0)),
                 fixed_below=0.0, ground_height=-0.1, camera=WALL_CAMERA,
                 knocked_out_beyond=0.5,  # 0.4 m behind the wall's back face
                 # Behind the wall, where the knocked-out pieces land.
                 views={"behind": dict(position=(-1.6, 6.6, 3.4), focal_point=(1.0, 1.0, 0.3),
                                       view_up=(0, 0, 1))})


SCENES = {
    "glass": Scene(
        "glass", "a glass slab held at its rim, struck in the middle by a heavy weight (Fig. 1)",
        _glass, max_volume=2e-5, **GLASS, end_time=0.03, frame_interval=0.001,
        paper_minutes_per_second=273.0,
        # An 80 kg steel ball (7,850 kg/m^3: 13.5 cm radius) 1 mm above the slab at 40 m/s
        # (an 82 m drop): at 25 m/s the slab cracks radially underneath and in a ring on top
        # but stays one piece.
        ball=dict(center=(0.02, 0.01, 0.391 + 0.135), radius=0.135, mass=80.0,
                  velocity=(0.0, 0.0, -40.0)),
        fixed_rim=0.03,
        camera=dict(position=(0.9, -1.1, 1.0), focal_point=(0.0, 0.0, 0.25), view_up=(0, 0, 1)),
        # The underside, where the radial cracks run.
        views={"below": dict(position=(0.3, -0.5, -0.6), focal_point=(0.0, 0.0, 0.3),
                             view_up=(0, 0, 1))}),
    # The walls until some of the pieces knocked out behind them have landed: at 0.5 s every
    # one of at least 1 % was still falling; the heavy ball throws them higher and farther
    # (at 0.7 s none of wall-heavy's was down yet, at 0.85 s four are).
    "wall": _wall_scene("wall", "an adobe wall fixed to the ground, hit by a wrecking ball (Fig. 7)",
                        ADOBE, ball_mass=400.0, paper_minutes=399.0, end_time=0.7),
    "wall-heavy": _wall_scene("wall-heavy",
                              "the same wall hit by a wrecking ball of 50 times the mass (Fig. 8)",
                              ADOBE_HEAVY, ball_mass=20000.0, paper_minutes=1098.0, end_time=0.85),
}
for _k, (_tau, _minutes) in enumerate(zip((52.9, 39.6, 33.1, 13.2), (109.0, 115.0, 127.0, 156.0)), 1):
    SCENES[f"bowl-{_k}"] = Scene(
        f"bowl-{_k}", f"a bowl dropped on the ground, toughness {_tau} (Fig. 11, {_k} of 4)",
        _bowl, max_volume=2e-6, **BOWL, tau=_tau, end_time=0.05, frame_interval=0.002,
        paper_minutes_per_second=_minutes, initial_velocity=(0.0, 0.0, -BOWL_DROP_SPEED),
        camera=BOWL_CAMERA)
