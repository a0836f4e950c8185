"""The README's example (Examples/solver_stress_cracks.py) runs, tags the hole's edge, and
renders what the baseline image shows: VTK's image comparison and the tight colour one
(conftest.image_check), paired with the numbers the colours stand for: every node's
FractureMargin is Kirsch's largest principal stress there less the threshold, and the
colour map's ends are the threshold's -2.6 SIGMA (blue, the hole's flanks, where the hoop
stress is compressive) and 3 SIGMA - 2.6 SIGMA (red, at (0, +-A))."""
import math
import pathlib

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

from conftest import load_example

ROOT = pathlib.Path(__file__).parents[2]
SIGMA, A, STRENGTH = 1.0e6, 0.01, 2.6e6




def kirsch_max_principal(x, y):
    """The largest principal stress of Kirsch's plane-stress field (remote SIGMA along x),
    with the out-of-plane 0, from the polar closed form."""
    r2, t = x * x + y * y, np.arctan2(y, x)
    a2 = A * A / r2
    c2, s2 = np.cos(2 * t), np.sin(2 * t)
    srr = SIGMA / 2 * (1 - a2) + SIGMA / 2 * (1 - 4 * a2 + 3 * a2 * a2) * c2
    stt = SIGMA / 2 * (1 + a2) - SIGMA / 2 * (1 + 3 * a2 * a2) * c2
    srt = -SIGMA / 2 * (1 + 2 * a2 - 3 * a2 * a2) * s2
    in_plane = (srr + stt) / 2 + np.hypot((srr - stt) / 2, srt)
    return np.maximum(in_plane, 0.0)


def test_example_tags_and_renders(display, baseline_dir, image_check):
    example = load_example("solver_stress_cracks")
    criterion = example.tag(str(ROOT / "Data" / "plate_with_hole_S.vtu"))
    assert criterion.GetNumberOfCandidates() > 0
    assert criterion.GetThreshold() == STRENGTH
    assert criterion.GetWorstMargin() == pytest.approx(0.4e6, rel=1e-5)  # 3 SIGMA - 2.6 SIGMA

    # The numbers behind the colours: every node's margin against Kirsch (S is stored in
    # single precision: 1 Pa in 1e6).
    out = criterion.GetOutput()
    X = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    pd = out.GetPointData()
    margin = vtk_to_numpy(pd.GetArray("FractureMargin"))
    expected = kirsch_max_principal(X[:, 0], X[:, 1]) - STRENGTH
    assert np.abs(margin - expected).max() < 1e-5 * SIGMA
    # The colour map's range is the data's: blue at -2.6 SIGMA on the hole's flanks (theta 0
    # and 180 deg: hoop stress -SIGMA, so the largest principal is 0), red at 0.4 SIGMA on
    # its top and bottom; the far field, SIGMA along x, at -1.6 SIGMA.
    r = np.hypot(X[:, 0], X[:, 1])
    theta = np.degrees(np.arctan2(X[:, 1], X[:, 0]))
    assert margin.min() == pytest.approx(-STRENGTH, abs=1.0)
    assert margin.max() == pytest.approx(criterion.GetWorstMargin(), abs=1e-6)
    flank = (r < A * 1.0001) & ((np.abs(theta) < 10) | (np.abs(theta) > 170))
    assert flank.sum() > 0 and np.abs(margin[flank] + STRENGTH).max() < 1.0
    top = (r < A * 1.0001) & (np.abs(np.abs(theta) - 90) < 0.1)
    assert top.sum() == 4 and np.abs(margin[top] - 0.4 * SIGMA).max() < 1.0
    far = r > 0.075
    assert np.abs(margin[far] + 1.6 * SIGMA).max() < 0.06 * SIGMA
    # The candidates (the black lines): exactly the nodes on the hole's edge where the hoop
    # stress SIGMA (1 - 2 cos 2 theta) exceeds 2.6 SIGMA, |theta -+ 90 deg| < 18.43 deg, with
    # normals along the hoop direction.
    cand = vtk_to_numpy(pd.GetArray("FractureCandidate")).astype(bool)
    hoop_peak = (r < A * 1.0001) & (1 - 2 * np.cos(2 * np.radians(theta)) > STRENGTH / SIGMA)
    assert np.array_equal(cand, hoop_peak)
    normal = vtk_to_numpy(pd.GetArray("FractureNormal"))[cand]
    hoop = np.stack([-np.sin(np.radians(theta[cand])), np.cos(np.radians(theta[cand]))], 1)
    assert np.abs((normal[:, :2] * hoop).sum(1)).min() > 0.999
    print(f"margins: Kirsch to {np.abs(margin - expected).max():.3g} Pa, range "
          f"[{margin.min():.6g}, {margin.max():.6g}], far field "
          f"{margin[far].mean() / SIGMA:.4f} SIGMA; {cand.sum()} candidates at "
          f"{math.degrees(math.acos(-0.8) / 2):.2f}..{180 - math.degrees(math.acos(-0.8) / 2):.2f} deg")

    window = example.render(criterion, None)
    image_check(window, baseline_dir / "TestSolverStressCracks.png")
