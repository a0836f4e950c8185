import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# The colour check VTK's comparison lacks (the same rule as Testing/Cxx/FractureTestRendering.h).
# vtkTesting.RegressionTest (vtkImageDifference with a per-channel threshold of 105 and 3x3
# averaging) passes a picture darkened by 20 %, a colour map shifted by 12 % of its range, and
# the glass scene with red and blue swapped. Here the two images are compared without
# averaging: a channel may differ by TIGHT_THRESHOLD levels (of 255) before it counts, and
# vtkImageDifference's thresholded error (the sum over pixels of the excess over the threshold
# in R, G and B, divided by 3 * 255) must stay under TIGHT_BOUND, a few pixels' worth of wrong
# colour. A pixel may still match one up to two pixels away (AllowShift, as in VTK's own
# check): a recoloured region matches none there, an edge moved by a fraction of a pixel does
# (the glass scene's ball, 40 um lower after a contact change, moved 60 silhouette pixels: 3.3
# without the shift, 1.0 with it; the corrupted baselines give 240 to 95,000). Rendering here
# is deterministic (Mesa llvmpipe under Xvfb, sequential SMP): the example's picture
# reproduces its baseline exactly (0).
TIGHT_THRESHOLD = 8
TIGHT_BOUND = 5.0


def read_png(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    assert reader.CanReadFile(str(path)), f"cannot read {path}"
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def grab_window(window):
    """What `window` shows, as RGB vtkImageData (the way vtkTesting grabs it)."""
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    return grab.GetOutput()


def compare_tightly(image, baseline, diff_path=None):
    """`image` (vtkImageData, a render window or a PNG path) against the PNG `baseline`, as
    above. Returns (thresholded error, pixels where a channel differs by more than the
    threshold); with `diff_path`, writes the thresholded difference there (amplified) when the
    error exceeds TIGHT_BOUND."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkImagingCore import vtkImageDifference
    if isinstance(image, (str, pathlib.Path)):
        image = read_png(image)
    elif image.IsA("vtkRenderWindow"):
        image = grab_window(image)
    expected = read_png(baseline)
    assert image.GetDimensions() == expected.GetDimensions(), \
        f"picture {image.GetDimensions()} and baseline {expected.GetDimensions()} differ in size"
    assert image.GetNumberOfScalarComponents() == expected.GetNumberOfScalarComponents() == 3
    difference = vtkImageDifference()
    difference.SetInputData(image)
    difference.SetImageData(expected)
    difference.SetThreshold(TIGHT_THRESHOLD)
    difference.AllowShiftOn()
    difference.AveragingOff()
    difference.Update()
    error = difference.GetThresholdedError()
    excess = vtk_to_numpy(difference.GetOutput().GetPointData().GetScalars())
    over = int((excess.reshape(-1, 3).max(axis=1) > 0).sum())
    if diff_path is not None and error > TIGHT_BOUND:
        from vtkmodules.vtkImagingCore import vtkImageShiftScale
        from vtkmodules.vtkIOImage import vtkPNGWriter
        amplify = vtkImageShiftScale()
        amplify.SetInputConnection(difference.GetOutputPort())
        amplify.SetScale(4)
        amplify.ClampOverflowOn()
        amplify.SetOutputScalarTypeToUnsignedChar()
        writer = vtkPNGWriter()
        writer.SetFileName(str(diff_path))
        writer.SetInputConnection(amplify.GetOutputPort())
        writer.Write()
    return error, over


@pytest.fixture
def baseline_dir():
    """The baseline images (FRACTURE_BASELINE_DIR under ctest)."""
    return pathlib.Path(os.environ.get("FRACTURE_BASELINE_DIR",
                                       ROOT / "Testing" / "Data" / "Baseline"))


@pytest.fixture
def image_check(tmp_path):
    """check(image, baseline): VTK's regression test (vtkTesting, threshold 0.15) and the
    tight colour comparison above, both run and both asserted; the differences go to
    tmp_path. `image` is a render window or a PNG path."""
    from vtkmodules.vtkTestingRendering import vtkTesting

    def check(image, baseline):
        testing = vtkTesting()
        for arg in ("-V", str(baseline), "-T", str(tmp_path)):
            testing.AddArgument(arg)
        if isinstance(image, (str, pathlib.Path)):
            from vtkmodules.vtkIOImage import vtkPNGReader
            reader = vtkPNGReader()
            reader.SetFileName(str(image))
            reader.Update()
            regression = testing.RegressionTest(reader, 0.15)
        else:
            testing.SetRenderWindow(image)
            regression = testing.RegressionTest(0.15)
        name = pathlib.Path(baseline).stem
        error, over = compare_tightly(image, baseline, tmp_path / f"{name}.tight.diff.png")
        print(f"{name}: vtkTesting {'passed' if regression == vtkTesting.PASSED else 'FAILED'}; "
              f"tight comparison (per channel > {TIGHT_THRESHOLD}, shift allowed, no averaging): "
              f"thresholded error {error:.6g} (bound {TIGHT_BOUND}), {over} pixels over")
        assert regression == vtkTesting.PASSED, f"VTK's image comparison failed, see {tmp_path}"
        assert error <= TIGHT_BOUND, \
            f"the colours differ from the baseline's: thresholded error {error:.6g}, see {tmp_path}"
    return check


@pytest.fixture
def data_dir():
    return pathlib.Path(os.environ.get("FRACTURE_DATA_DIR", ROOT / "Data"))


@pytest.fixture
def display():
    """An X display to render on. Under ctest (FRACTURE_REQUIRE_DISPLAY=1) a missing one fails
    the test, so that image checks never pass by being skipped; elsewhere it skips."""
    if not os.environ.get("DISPLAY"):
        if os.environ.get("FRACTURE_REQUIRE_DISPLAY"):
            pytest.fail("no X display: run the suite under xvfb-run -a (scripts/test.sh does)")
        pytest.skip("needs an X display (xvfb-run)")


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


@pytest.fixture
def update_errors():
    """A function that updates an algorithm and returns (the executive's result, the error
    messages the algorithm and its executive raised)."""
    from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand

    def update(algorithm):
        messages = []

        def on_error(caller, event, calldata=None):
            messages.append(calldata)
        on_error.CallDataType = VTK_STRING
        executive = algorithm.GetExecutive()
        tags = [(o, o.AddObserver(vtkCommand.ErrorEvent, on_error)) for o in (algorithm, executive)]
        result = executive.Update()
        for observed, tag in tags:
            observed.RemoveObserver(tag)
        return result, messages
    return update


def pytest_configure(config):
    # Whole simulations: the sanitizer build (10-50x slower) leaves them out, see CMakeLists.txt.
    config.addinivalue_line("markers", "slow: runs a scene-sized simulation")


def load_example(name):
    """Examples/<name>.py as a module (the tests run the README's examples)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, ROOT / "Examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
