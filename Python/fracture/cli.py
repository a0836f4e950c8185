"""Command line: ``python3 -m fracture SUBCOMMAND ...``.

Subcommands read and write files VTK can read:
    tetrahedralize SURFACE --out MESH.vtu [--png PICTURE.png] [quality options]
    stress MESH --out RESULT.vtu [--youngs-modulus E] [--poisson-ratio NU] [--law LAW]
    criterion DATA --out TAGGED.vtu [--tensor NAME --cells] [--tensor-layout L] [--criterion C] [--threshold T]
    split TAGGED.vtu --out PIECES.vtu [--cracks CRACKS.vtp] [--snap-distance D] [--snap-angle A] [quality bounds]
    levelset PIECES.vtu --out FRAGMENTS.vdb [--surfaces SMOOTH.vtp] [--voxel-size H]
    simulate SCENE --out DIR [--end-time SECONDS] [material and run options]
SCENE is a scene of the paper (glass, wall, wall-heavy, bowl-1 .. bowl-4) or a surface or
tet mesh file; `simulate` writes DIR/SCENE.pvd with its frames, DIR/summary.json, PNG
pictures, an Ogg Theora animation and the last frame's fragments as OpenVDB level sets.
SURFACE is a file (.stl .obj .ply .vtp .vtk .vtu) or the name of a bundled surface
(glass_slab, wall, bowl, sphere, notched_bar).
"""
import argparse
import dataclasses
import json
import os
import sys
import time
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData


def read_data(path):
    """A vtkDataSet read with VTK's reader for the file's extension."""
    from vtkmodules import vtkIOGeometry, vtkIOLegacy, vtkIOPLY, vtkIOXML
    readers = {
        ".stl": vtkIOGeometry.vtkSTLReader, ".obj": vtkIOGeometry.vtkOBJReader,
        ".ply": vtkIOPLY.vtkPLYReader, ".vtp": vtkIOXML.vtkXMLPolyDataReader,
        ".vtu": vtkIOXML.vtkXMLUnstructuredGridReader, ".vtk": vtkIOLegacy.vtkDataSetReader,
    }
    ext = os.path.splitext(path)[1].lower()
    if ext == ".frd":  # CalculiX's result file
        if not os.path.exists(path):
            raise SystemExit(f"fracture: no such file '{path}'")
        from .calculix import read_frd
        return read_frd(path)
    if ext not in readers:
        raise SystemExit(f"fracture: cannot read '{path}': use one of {', '.join(readers)}, .frd")
    if not os.path.exists(path):
        raise SystemExit(f"fracture: no such file '{path}'")
    reader = readers[ext]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write_data(data, path):
    """Write with VTK's XML writer matching the data type (.vtu, .vtp)."""
    from vtkmodules import vtkIOXML
    writer = (vtkIOXML.vtkXMLPolyDataWriter() if isinstance(data, vtkPolyData)
              else vtkIOXML.vtkXMLUnstructuredGridWriter())
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        raise SystemExit(f"fracture: could not write '{path}'")


def surface_or_file(spec):
    from . import surfaces
    if spec in surfaces.SURFACES:
        return surfaces.SURFACES[spec]()
    return read_data(spec)


def _collect_errors(algorithm):
    """A list that fills with the algorithm's error messages, to print them plainly."""
    messages = []

    def on_error(caller, event, calldata=None):
        messages.append(calldata or "")
    on_error.CallDataType = VTK_STRING  # receive the message text
    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)
    return messages


def _progress_line(algorithm, label):
    """A progress line on stderr, rewritten in place, ended once the algorithm is done."""
    shown = [-1.0]

    def report(caller, event):
        progress = caller.GetProgress()
        if shown[0] >= 1.0 or (progress < 1.0 and progress - shown[0] < 0.005):
            return  # done (later updates, e.g. of cached frames, say nothing), or too soon
        shown[0] = progress
        sys.stderr.write(f"\r{label}: {100 * progress:5.1f} %" + ("\n" if progress >= 1.0 else ""))
        sys.stderr.flush()
    algorithm.AddObserver(vtkCommand.ProgressEvent, report)


def cmd_tetrahedralize(args):
    from . import vtkTetGenTetrahedralize
    surface = surface_or_file(args.surface)
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetRadiusEdgeRatio(args.radius_edge_ratio)
    tetgen.SetMinDihedralAngle(args.min_dihedral_angle)
    tetgen.SetMaxVolume(args.max_volume)
    tetgen.SetRelativeMaxVolume(args.relative_max_volume)
    tetgen.SetPreserveSurface(args.preserve_surface)
    tetgen.SetOptimizationLevel(args.optimization_level)
    tetgen.SetMaxDihedralAngle(args.max_dihedral_angle)
    tetgen.SetRepair(args.repair)
    tetgen.SetRepairTolerance(args.repair_tolerance)
    if args.switches:
        tetgen.SetSwitches(args.switches)
    tetgen.SetInputData(surface)
    seconds = run_filter(tetgen, "tetrahedralize")
    if seconds is None:
        return 1
    grid = tetgen.GetOutput()
    write_data(grid, args.out)
    summary = {"input": args.surface, "output": args.out, "points": grid.GetNumberOfPoints(),
               "tets": grid.GetNumberOfCells(), "seconds": round(seconds, 4)}
    if args.png:
        from .render import render_clipped_mesh
        render_clipped_mesh(grid, args.png)
        summary["png"] = args.png
    print(json.dumps(summary))
    return 0


def _laws():
    from . import vtkElasticStress
    return {"stvk": vtkElasticStress.ST_VENANT_KIRCHHOFF, "linear": vtkElasticStress.LINEAR,
            "corotated": vtkElasticStress.COROTATED}


LAWS = ("stvk", "linear", "corotated")


def run_filter(algorithm, label):
    """Update with a progress line; on failure print the filter's errors and return None."""
    errors = _collect_errors(algorithm)
    _progress_line(algorithm, label)
    start = time.perf_counter()
    ok = algorithm.GetExecutive().Update()
    seconds = time.perf_counter() - start
    if not ok:
        print(f"fracture {label} failed: " + " ".join(m.strip() for m in errors), file=sys.stderr)
        return None
    return seconds


def cmd_stress(args):
    from . import vtkElasticStress
    mesh = read_data(args.mesh)
    stress = vtkElasticStress()
    stress.SetYoungsModulus(args.youngs_modulus)
    stress.SetPoissonRatio(args.poisson_ratio)
    stress.SetMaterialLaw(_laws()[args.law])
    stress.SetPaperStrainConvention(args.paper_strain)
    stress.SetInputArrayToProcess(0, 0, 0, 0, args.displacement)  # 0: point data
    stress.SetInputData(mesh)
    seconds = run_filter(stress, "stress")
    if seconds is None:
        return 1
    out = stress.GetOutput()
    write_data(out, args.out)
    rng = out.GetCellData().GetArray("MaxPrincipalStress").GetRange()
    print(json.dumps({"input": args.mesh, "output": args.out, "tets": out.GetNumberOfCells(),
                      "max_principal_stress": [rng[0], rng[1]],
                      "inverted_tets": stress.GetNumberOfInvertedTets(),
                      "seconds": round(seconds, 4)}))
    return 0


CRITERIA = {"separation": "SeparationTensor", "max-principal": "MaxPrincipalStress",
            "von-mises": "VonMises", "tresca": "Tresca", "mohr-coulomb": "MohrCoulomb"}


def cmd_criterion(args):
    from . import vtkFractureCriterion
    data = read_data(args.data)
    criterion = vtkFractureCriterion()
    getattr(criterion, "SetCriterionTo" + CRITERIA[args.criterion])()
    criterion.SetThreshold(args.threshold)
    criterion.SetCompressiveStrength(args.compressive_strength)
    getattr(criterion, "SetTensorLayoutTo" + {"vtk": "VTK", "abaqus": "Abaqus", "voigt": "Voigt"}[args.tensor_layout])()
    if args.tensor:
        criterion.SetInputArrayToProcess(0, 0, 0, 1 if args.cells else 0, args.tensor)
    criterion.SetInputData(data)
    seconds = run_filter(criterion, "criterion")
    if seconds is None:
        return 1
    write_data(criterion.GetOutput(), args.out)
    print(json.dumps({"input": args.data, "output": args.out,
                      "candidates": criterion.GetNumberOfCandidates(),
                      "worst_margin": criterion.GetWorstMargin(), "seconds": round(seconds, 4)}))
    return 0


def add_split_quality_arguments(parser):
    """The quality-aware snapping's bounds (vtkFractureSplit and the simulation alike)."""
    parser.add_argument("--min-quality", type=float,
                        help="no cut leaves a tet of shape quality under this (0 flat, 1 regular; "
                             "default 0.2)")
    parser.add_argument("--min-size", type=float,
                        help="no cut leaves a tet under this fraction of the median input tet's "
                             "size (default 0.3; the simulation 0.5)")
    parser.add_argument("--max-snap-distance", type=float,
                        help="the farthest a cut snaps, a fraction of its edge (default 0.5)")
    parser.add_argument("--refuse-score", type=float,
                        help="a node is not split when every snap leaves a tet under this "
                             "fraction of either bound (default 0.25; the simulation 0.5; 0: always "
                             "split)")


def set_split_quality(algorithm, args):
    for value, setter in ((args.min_quality, algorithm.SetMinimumQuality),
                          (args.min_size, algorithm.SetMinimumSize),
                          (args.max_snap_distance, algorithm.SetMaximumSnapDistance),
                          (args.refuse_score, algorithm.SetRefuseScore)):
        if value is not None:
            setter(value)


def cmd_split(args):
    from . import vtkFractureSplit
    split = vtkFractureSplit()
    split.SetInputData(read_data(args.mesh))
    split.SetSnapDistance(args.snap_distance)
    split.SetSnapAngle(args.snap_angle)
    split.SetMaxSplits(args.max_splits)
    set_split_quality(split, args)
    seconds = run_filter(split, "split")
    if seconds is None:
        return 1
    write_data(split.GetOutput(), args.out)
    summary = {"input": args.mesh, "output": args.out, "splits": split.GetNumberOfSplits(),
               "fragments": split.GetNumberOfFragments(),
               "tets": split.GetOutput().GetNumberOfCells(), "seconds": round(seconds, 4)}
    if args.cracks:
        write_data(split.GetCrackSurface(), args.cracks)
        summary["cracks"] = args.cracks
    print(json.dumps(summary))
    return 0


def cmd_levelset(args):
    from . import vtkFragmentLevelSet, vtkOpenVDBWriter
    pieces = read_data(args.mesh)
    writer = vtkOpenVDBWriter()
    writer.SetInputData(pieces)
    writer.SetFileName(args.out)
    writer.SetVoxelSize(args.voxel_size)
    writer.SetRelativeVoxelSize(args.relative_voxel_size)
    writer.SetDensity(args.density)
    errors = _collect_errors(writer)
    start = time.perf_counter()
    if not writer.Write() or errors:
        print("fracture levelset failed: " + " ".join(m.strip() for m in errors), file=sys.stderr)
        return 1
    summary = {"input": args.mesh, "output": args.out, "seconds": round(time.perf_counter() - start, 4)}
    if args.surfaces:
        levels = vtkFragmentLevelSet()
        levels.SetInputData(pieces)
        levels.SetVoxelSize(args.voxel_size)
        levels.SetRelativeVoxelSize(args.relative_voxel_size)
        levels.SetDensity(args.density)
        if run_filter(levels, "levelset") is None:
            return 1
        write_data(levels.GetOutput(), args.surfaces)
        summary["surfaces"] = args.surfaces
        summary["fragments"] = levels.GetFragmentTable().GetNumberOfRows()
    print(json.dumps(summary))
    return 0


def _scene_for(args):
    """The named scene, or one made from a user's file and the command-line materials."""
    from . import scenes
    # What the command line gives replaces the scene's own (a user's file starts from the
    # glass's constants of Table 1).
    given = {}
    if args.lame:
        given.update(lam=args.lame[0], mu=args.lame[1])
    if args.damping:
        given.update(phi=args.damping[0], psi=args.damping[1])
    for key, value in (("rho", args.density), ("tau", args.toughness)):
        if value is not None:
            given[key] = value
    if args.max_volume > 0:  # a coarser or finer mesh of the same scene
        given["max_volume"] = args.max_volume
    if args.ball:  # another obstacle
        x, y, z, r, m, vx, vy, vz = args.ball
        given["ball"] = dict(center=(x, y, z), radius=r, mass=m, velocity=(vx, vy, vz))
    if args.velocity:
        given["initial_velocity"] = tuple(args.velocity)
    if args.scene in scenes.SCENES:
        return dataclasses.replace(scenes.SCENES[args.scene], **given), None
    data = read_data(args.scene)
    name = os.path.splitext(os.path.basename(args.scene))[0]
    glass = scenes.GLASS
    scene = scenes.Scene(name, f"the user's {args.scene}", lambda: data, args.max_volume,
                         **{**glass, **given},
                         end_time=args.end_time or 0.05, frame_interval=args.frame_interval or 0.002,
                         paper_minutes_per_second=float("nan"))
    bounds = data.GetBounds()
    scene.camera = dict(focal_point=[(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)])
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    f = scene.camera["focal_point"]
    scene.camera["position"] = (f[0] + 1.5 * size, f[1] - 2.0 * size, f[2] + 1.5 * size)
    return scene, data


def _mesh_of(scene, data):
    """The scene's tet mesh: TetGen on its surface, or the user's tet mesh as it is."""
    from . import vtkTetGenTetrahedralize
    if data is not None and not isinstance(data, vtkPolyData):
        return data
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(scene.surface())
    tetgen.SetMaxVolume(scene.max_volume)
    tetgen.SetRadiusEdgeRatio(1.5)
    tetgen.SetMinDihedralAngle(12.0)
    # The worst tet sets the step: optimise the flattest away.
    tetgen.SetOptimizationLevel(9)
    tetgen.SetMaxDihedralAngle(120.0)
    if run_filter(tetgen, "tetrahedralize") is None:
        raise SystemExit(1)
    return tetgen.GetOutput()


def _add_point_array(grid, name, values, components):
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    for value in values:
        array.InsertNextTuple(value if components > 1 else (value,))
    grid.GetPointData().AddArray(array)


def cmd_simulate(args):
    from . import vtkBrittleFractureSimulation, vtkOpenVDBWriter
    from .render import FrameRenderer, write_png
    if "VTK_SMP_BACKEND_IN_USE" not in os.environ:
        # Both cores for the step's loops of at least 20,000 tets or nodes (the filter keeps
        # smaller ones on one thread: VTK 9.2's STDThread backend starts its threads anew on
        # every loop, which costs more than it saves below that; see the README).
        from vtkmodules.vtkCommonCore import vtkSMPTools
        vtkSMPTools.SetBackend("STDThread")
    scene, data = _scene_for(args)
    os.makedirs(args.out, exist_ok=True)
    grid = _mesh_of(scene, data)
    points = [grid.GetPoint(p) for p in range(grid.GetNumberOfPoints())]
    if scene.fixed_rim is not None:
        b = grid.GetBounds()
        rim = scene.fixed_rim
        _add_point_array(grid, "Fixed", [float(x < b[0] + rim or x > b[1] - rim or
                                                y < b[2] + rim or y > b[3] - rim)
                                          for x, y, _ in points], 1)
    if any(scene.initial_velocity):
        _add_point_array(grid, "Velocity", [scene.initial_velocity] * len(points), 3)

    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(grid)
    sim.SetLameParameters(scene.lam, scene.mu)
    sim.SetDampingPhi(scene.phi)
    sim.SetDampingPsi(scene.psi)
    sim.SetDensity(scene.rho)
    sim.SetToughness(scene.tau)
    sim.SetGroundHeight(scene.ground_height)
    if scene.fixed_below is not None:
        sim.FixNodesBelowOn()
        sim.SetFixedHeight(scene.fixed_below)
    if scene.ball:
        sim.ObstacleOn()
        sim.SetObstacleCenter(*scene.ball["center"])
        sim.SetObstacleRadius(scene.ball["radius"])
        sim.SetObstacleMass(scene.ball["mass"])
        sim.SetObstacleVelocity(*scene.ball["velocity"])
    sim.SetEndTime(args.end_time or scene.end_time)
    sim.SetFrameInterval(args.frame_interval or scene.frame_interval)
    if args.courant:
        sim.SetCourantNumber(args.courant)
    if args.explicit_damping:
        sim.ImplicitDampingOff()
    if args.explicit_stiff_tets:
        sim.ImplicitStiffTetsOff()
    if args.no_fragment_contact:
        sim.FragmentContactOff()
    for value, setter in ((args.snap_distance, sim.SetSnapDistance), (args.snap_angle, sim.SetSnapAngle),
                          (args.min_step_fraction, sim.SetMinimumStepFraction),
                          (args.crack_speed, sim.SetMaximumCrackSpeed),
                          (args.stiff_step_fraction, sim.SetStiffStepFraction),
                          (args.contact_separation_speed, sim.SetContactSeparationSpeed)):
        if value is not None:
            setter(value)
    set_split_quality(sim, args)
    pvd = os.path.join(args.out, scene.name + ".pvd")
    sim.SetFileName(pvd)

    start = time.perf_counter()
    failed = run_filter(sim, f"simulate {scene.name}") is None
    seconds = time.perf_counter() - start  # a failed run's too: its steps' phases are timed
    tets = sim.GetOutput().GetNumberOfCells()
    summary = {
        "scene": scene.name, "description": scene.description, "pvd": pvd,
        "tets_initial": sim.GetNumberOfInitialTets(), "tets_final": tets,
        "nodes_final": sim.GetOutput().GetNumberOfPoints(),
        "fragments": sim.GetNumberOfFragments(),
        "fragments_1pct": sim.GetNumberOfFragmentsOnePercent(),
        "largest_fragment_fraction": sim.GetLargestFragmentFraction(),
        "inverted_tets_max": sim.GetMaxInvertedTets(),
        "min_dihedral_angle": sim.GetMinDihedralAngle(),
        "fragment_penetration_max": sim.GetMaxFragmentPenetration(),
        "obstacle_penetration_max": sim.GetMaxObstaclePenetration(),
        "fracture_events": sim.GetNumberOfFractureEvents(), "steps": sim.GetNumberOfSteps(),
        "simulated_time": sim.GetSimulatedTime(), "time_step": sim.GetCurrentTimeStep(),
        "median_tet_step": sim.GetMedianTetStep(), "min_tet_step": sim.GetMinimumTetStep(),
        "implicit_damping": bool(sim.GetImplicitDamping()),
        "implicit_stiff_tets": bool(sim.GetImplicitStiffTets()),
        "stiff_tets_max": sim.GetMaxStiffTets(),
        "stiff_step_fraction": sim.GetStiffStepFraction(),
        "contact_separation_speed": sim.GetContactSeparationSpeed(),
        "damping_iterations": sim.GetNumberOfDampingIterations(),
        "contact_pair_searches": sim.GetNumberOfContactPairSearches(),
        "contact_pair_updates": sim.GetNumberOfContactPairUpdates(),
        "pinched_nodes": sim.GetNumberOfPinchedNodes(),
        "step_seconds": {sim.GetPhaseName(i): round(sim.GetPhaseSeconds(i), 3)
                         for i in range(sim.GetNumberOfPhases())},
        "softened_tets": sim.GetNumberOfSoftenedTets(),
        "removed_tets": sim.GetNumberOfRemovedTets(),
        "removed_volume_fraction": sim.GetRemovedVolumeFraction(),
        "softened_volume_fraction": sim.GetSoftenedVolumeFraction(),
        "wall_time": round(seconds, 3), "failed": failed,
        "material": {"lambda": scene.lam, "mu": scene.mu, "phi": scene.phi, "psi": scene.psi,
                     "rho": scene.rho, "tau": scene.tau},
    }
    if not failed:
        from .frames import knocked_out, piece_shares
        summary["fragment_shares_1pct"] = [round(s, 4) for s in piece_shares(sim.GetOutput())]
        if scene.knocked_out_beyond is not None:
            count, on_ground = knocked_out(sim.GetOutput(), scene.knocked_out_beyond,
                                           scene.ground_height)
            summary["knocked_out_1pct"] = count
            summary["knocked_out_on_ground"] = on_ground
    # The rest of the filter's time: frames (fragments, checks, field data) and their files.
    summary["frames_and_output_seconds"] = round(
        seconds - sum(summary["step_seconds"].values()), 3)
    if not failed and sim.GetSimulatedTime() > 0:
        summary["minutes_per_simulated_second"] = seconds / 60 / sim.GetSimulatedTime()
        summary["paper_minutes_per_simulated_second"] = scene.paper_minutes_per_second
        summary["tet_steps_per_second"] = (sim.GetNumberOfSteps() * (tets + summary["tets_initial"])
                                           / 2 / seconds)

    def write_summary():
        with open(os.path.join(args.out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2)

    # The level sets and the summary first: a picture that cannot be made loses nothing else.
    if not failed and not args.no_pictures:
        vdb = vtkOpenVDBWriter()
        vdb.SetInputData(sim.GetOutput())
        vdb.SetFileName(os.path.join(args.out, scene.name + ".vdb"))
        vdb.SetDensity(scene.rho)
        _progress_line(vdb, f"write {scene.name}.vdb")
        if vdb.Write():
            summary["vdb"] = vdb.GetFileName()
    write_summary()
    # VTK's X11 render window aborts the process without an X server: no pictures then.
    can_render = bool(os.environ.get("DISPLAY")) or sys.platform in ("win32", "darwin")
    if not failed and not args.no_pictures and not can_render:
        print("no pictures: DISPLAY is not set (run under xvfb-run for the PNGs and the "
              "animation); the frames, summary.json and the .vdb are written", file=sys.stderr)
    if not failed and not args.no_pictures and can_render:
        from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
        times = sim.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
        renderer = FrameRenderer(scene.camera, scene.ground_height)
        from vtkmodules.vtkIOOggTheora import vtkOggTheoraWriter
        from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
        grab = vtkWindowToImageFilter()
        grab.SetInput(renderer.window)
        grab.ReadFrontBufferOff()
        movie = vtkOggTheoraWriter()
        movie.SetInputConnection(grab.GetOutputPort())
        movie.SetFileName(os.path.join(args.out, scene.name + ".ogv"))
        movie.SetRate(max(1, round(len(times) / 4)))
        movie.Start()
        pictures = {0, len(times) // 2, len(times) - 1}
        for k, t in enumerate(times):
            # One line per phase, rewritten in place: the frames rendered so far.
            sys.stderr.write(f"\rrender {scene.name}: {k + 1}/{len(times)} frames"
                             + ("\n" if k + 1 == len(times) else ""))
            sys.stderr.flush()
            sim.UpdateTimeStep(t)
            renderer.show(sim.GetOutput(), sim.GetCrackSurface(), sim.GetObstacleSurface())
            grab.Modified()
            movie.Write()
            if k in pictures:
                write_png(renderer.window, os.path.join(args.out, f"{scene.name}_{k:04d}.png"))
        movie.End()
        write_png(renderer.window, os.path.join(args.out, scene.name + ".png"))
        renderer.close()
        summary["png"] = os.path.join(args.out, scene.name + ".png")
        for view, camera in scene.views.items():
            other = FrameRenderer(camera, scene.ground_height)
            other.show(sim.GetOutput(), sim.GetCrackSurface(), sim.GetObstacleSurface())
            summary[f"png_{view}"] = os.path.join(args.out, f"{scene.name}_{view}.png")
            write_png(other.window, summary[f"png_{view}"])
            other.close()
        summary["animation"] = movie.GetFileName()
        write_summary()
    print(json.dumps(summary))
    return 1 if failed else 0


def build_parser():
    parser = argparse.ArgumentParser(prog="python3 -m fracture", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    from . import __version__
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    t = sub.add_parser("tetrahedralize", help="fill a closed surface with tets (TetGen)")
    t.add_argument("surface", help="surface file or bundled surface name")
    t.add_argument("--out", required=True, help="output .vtu")
    t.add_argument("--png", help="also render the mesh, clipped to show inside, to this PNG")
    t.add_argument("--radius-edge-ratio", type=float, default=2.0)
    t.add_argument("--min-dihedral-angle", type=float, default=0.0, help="degrees")
    t.add_argument("--max-volume", type=float, default=0.0, help="absolute, in unit^3")
    t.add_argument("--relative-max-volume", type=float, default=0.0,
                   help="fraction of the enclosed volume")
    t.add_argument("--preserve-surface", action="store_true")
    t.add_argument("--optimization-level", type=int, default=2,
                   help="TetGen's mesh optimisation, 0 (none) to 9 (TetGen O; default 2)")
    t.add_argument("--max-dihedral-angle", type=float, default=0.0,
                   help="degrees the optimisation aims below (TetGen o/; 0: TetGen's 165)")
    t.add_argument("--repair", action="store_true",
                   help="repair the surface first: merge near points, drop collapsed and "
                        "duplicate triangles, fill holes, orient outward")
    t.add_argument("--repair-tolerance", type=float, default=1e-6,
                   help="points closer than this fraction of the bounding box diagonal merge")
    t.add_argument("--switches", help="raw TetGen switches (replace the options above)")
    t.set_defaults(run=cmd_tetrahedralize)

    s = sub.add_parser("stress", help="strain, stresses, nodal forces, separation tensor")
    s.add_argument("mesh", help="tet mesh (.vtu .vtk) with a point displacement array")
    s.add_argument("--out", required=True, help="output .vtu")
    s.add_argument("--displacement", default="Displacement", help="point array u = x - X")
    s.add_argument("--youngs-modulus", type=float, default=1e9)
    s.add_argument("--poisson-ratio", type=float, default=0.3)
    s.add_argument("--law", choices=sorted(LAWS), default="stvk")
    s.add_argument("--paper-strain", action="store_true",
                   help="report the 1999 paper's strain F^T F - I (the stresses do not change)")
    s.set_defaults(run=cmd_stress)

    c = sub.add_parser("criterion", help="tag the nodes that fail, with the fracture plane")
    c.add_argument("data", help="any VTK dataset with a 6- or 9-component stress tensor")
    c.add_argument("--out", required=True, help="output file (.vtu, .vtp)")
    c.add_argument("--tensor", help="tensor array (default: SeparationTensor, else CauchyStress)")
    c.add_argument("--cells", action="store_true", help="the tensor is a cell array")
    c.add_argument("--criterion", choices=sorted(CRITERIA), default="separation")
    c.add_argument("--threshold", type=float, default=1e6,
                   help="toughness (separation) or strength")
    c.add_argument("--compressive-strength", type=float, default=1e7, help="Mohr-Coulomb only")
    c.add_argument("--tensor-layout", choices=("vtk", "abaqus", "voigt"), default="vtk",
                   help="order of a 6-component tensor whose components are not named: "
                        "vtk XX YY ZZ XY YZ XZ, abaqus S11 S22 S33 S12 S13 S23, "
                        "voigt XX YY ZZ YZ XZ XY (named components are read by name)")
    c.set_defaults(run=cmd_criterion)

    p = sub.add_parser("split", help="split the mesh along the fracture planes of its candidates")
    p.add_argument("mesh", help="tet mesh with FractureCandidate, FractureNormal, FractureMargin")
    p.add_argument("--out", required=True, help="split mesh (.vtu)")
    p.add_argument("--cracks", help="also write the crack surface (.vtp)")
    p.add_argument("--snap-distance", type=float, default=0.05,
                   help="relative to the mean edge length at the node")
    p.add_argument("--snap-angle", type=float, default=0.1, help="radians")
    p.add_argument("--max-splits", type=int, default=1000000)
    add_split_quality_arguments(p)
    p.set_defaults(run=cmd_split)

    v = sub.add_parser("levelset", help="fragments as OpenVDB level sets (.vdb)")
    v.add_argument("mesh", help="split tet mesh with cell FragmentId")
    v.add_argument("--out", required=True, help="output .vdb")
    v.add_argument("--surfaces", help="also write the smooth fragment surfaces (.vtp)")
    v.add_argument("--voxel-size", type=float, default=0.0, help="absolute; 0: relative")
    v.add_argument("--relative-voxel-size", type=float, default=0.02,
                   help="fraction of each fragment's bounding diagonal")
    v.add_argument("--density", type=float, default=1000.0)
    v.set_defaults(run=cmd_levelset)

    m = sub.add_parser("simulate", help="run a fracture simulation (a paper scene or your mesh)")
    m.add_argument("scene", help="glass, wall, wall-heavy, bowl-1 .. bowl-4, or a surface/tet file")
    m.add_argument("--out", required=True, help="output folder")
    m.add_argument("--end-time", type=float, help="simulated seconds (default: the scene's)")
    m.add_argument("--frame-interval", type=float, help="seconds between frames")
    m.add_argument("--courant", type=float, help="fraction of the stable time step")
    m.add_argument("--no-fragment-contact", action="store_true",
                   help="no contact between fragments and across cracks")
    m.add_argument("--explicit-damping", action="store_true",
                   help="integrate the damping explicitly (its own, much smaller, step limit)")
    m.add_argument("--explicit-stiff-tets", action="store_true",
                   help="keep every tet's elasticity explicit (the smallest tet then sets the "
                        "step; by default tets that cannot keep it are integrated implicitly)")
    m.add_argument("--stiff-step-fraction", type=float,
                   help="a tet whose own stable step is below this fraction of the median "
                        "tet's is integrated implicitly (default 0.5)")
    m.add_argument("--snap-distance", type=float,
                   help="cuts closer to a vertex than this fraction of the local edge length "
                        "snap to it (default 0.05)")
    m.add_argument("--snap-angle", type=float, help="radians (default 0.1)")
    add_split_quality_arguments(m)
    m.add_argument("--min-step-fraction", type=float,
                   help="tets whose stable step is under this fraction of the median tet's are "
                        "softened, a last resort for bad input meshes (default 0: off)")
    m.add_argument("--crack-speed", type=float,
                   help="the fastest a crack runs, m/s (default 0: the Rayleigh wave speed)")
    m.add_argument("--contact-separation-speed", type=float,
                   help="the fastest contact pushes two pieces apart, m/s (default 1; 0: no "
                        "limit)")
    m.add_argument("--no-pictures", action="store_true", help="skip PNG, animation and .vdb")
    u = m.add_argument_group(
        "material and set-up: replace a scene's own; a user's file starts from Table 1's glass "
        "(lambda = mu = 1.04e8, phi 0, psi 6760, rho 2588, tau 10140)")
    u.add_argument("--lame", type=float, nargs=2, metavar=("LAMBDA", "MU"))
    u.add_argument("--damping", type=float, nargs=2, metavar=("PHI", "PSI"))
    u.add_argument("--density", type=float)
    u.add_argument("--toughness", type=float)
    u.add_argument("--max-volume", type=float, default=0.0,
                   help="TetGen's largest tet (m^3) for a surface")
    u.add_argument("--velocity", type=float, nargs=3, help="initial velocity")
    u.add_argument("--ball", type=float, nargs=8, metavar=("X", "Y", "Z", "R", "MASS", "VX", "VY", "VZ"),
                   help="a rigid ball obstacle")
    m.set_defaults(run=cmd_simulate)

    k = sub.add_parser("check", help="a viewer's check of a run's frames: pieces, inverted tets, "
                                     "vertices inside other pieces")
    k.add_argument("pvd", help="the run's DIR/SCENE.pvd")
    k.add_argument("--every", type=int, default=1, help="check every K-th frame (and the last)")
    k.set_defaults(run=cmd_check)
    return parser


def cmd_check(args):
    from .frames import check_run
    if args.every < 1:
        print("fracture check failed: --every must be at least 1", file=sys.stderr)
        return 1
    try:
        check_run(args.pvd, args.every)
    except (OSError, ValueError, KeyError, AttributeError, ET.ParseError) as error:
        print(f"fracture check failed: {args.pvd} is not a simulation's PVD with readable frames "
              f"(a tet grid with point ReferencePosition per frame): {error}", file=sys.stderr)
        return 1
    return 0


def main(argv=None):
    args = build_parser().parse_args(argv)
    return args.run(args)
