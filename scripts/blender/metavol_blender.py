"""MetaVol for Blender: keep the volume of a metaball animation (docs/blender.md).

One file, two uses. As a module, it holds the round trip's steps, which metavol_export.py and
metavol_import.py run from the command line. As an add-on (Edit > Preferences > Add-ons > Install, pick this
file), it adds a MetaVol panel to a metaball object's Data properties whose button exports the object, runs
MetaVol and keys the result: in-process through the metavol module when Blender's Python can import it, else
`metavol animate`, with the executable's path as the add-on's preference.

Blender's field is MetaVol's with the kernel "blender": stiffness * (1 - r^2 / R^2)^3 summed over the
elements, against the object's threshold. A scene exported here samples the object's world-space element
centres at every frame (and a capsule's world half-axis, which must hold still); R and q (radius and
stiffness) must hold still in the input, since they are what MetaVol adjusts.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import threading

import bpy
import mathutils

try:
    import metavol  # MetaVol's engine in Blender's own Python (docs/python.md): no process to start
except ImportError:
    metavol = None

bl_info = {
    "name": "MetaVol: keep metaball volume",
    "author": "MetaVol",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Data (metaball) > MetaVol",
    "description": "Keyframes radius and stiffness so that each body of a metaball animation keeps its volume",
    "category": "Animation",
}

PARAMS_HEADER = ["frame", "ball", "x", "y", "z", "radius", "density", "weight", "set"]
AXIS_COLUMNS = ["axis_x", "axis_y", "axis_z"]


class MetaVolError(Exception):
    """Bad input, with a message that names what is wrong; nothing has been written."""


def frame_range(text, scene):
    """A:B (both included) from text, or the scene's range when text is None."""
    if text is None:
        return scene.frame_start, scene.frame_end
    try:
        first, last = (int(part) for part in text.split(":"))
    except ValueError:
        raise MetaVolError(f'--frames: expected A:B with integers A <= B, got "{text}"')
    if first > last:
        raise MetaVolError(f"--frames: {first} comes after {last}")
    return first, last


def metaball_object(name):
    obj = bpy.data.objects.get(name)
    if obj is None:
        known = ", ".join(o.name for o in bpy.data.objects if o.type == "META") or "none"
        raise MetaVolError(f'no object named "{name}" (metaball objects here: {known})')
    if obj.type != "META":
        raise MetaVolError(f'object "{name}" is a {obj.type.lower()}, not a metaball')
    return obj


# --- export -------------------------------------------------------------------------------------------


def check_elements(obj):
    """Only positive, visible balls have a MetaVol model; everything else is listed in one message."""
    problems = []
    for i, e in enumerate(obj.data.elements):
        if e.type not in ("BALL", "CAPSULE"):
            problems.append(f"element {i} is a {e.type.lower()}")
        elif e.use_negative:
            problems.append(f"element {i} is negative")
        elif e.hide:
            problems.append(f"element {i} is hidden (Blender leaves it out of the surface)")
        elif not e.stiffness > 0:
            problems.append(f"element {i} has stiffness {e.stiffness:g}, and MetaVol needs it > 0")
    if not obj.data.elements:
        problems.append("it has no elements")
    if problems:
        raise MetaVolError(f'object "{obj.name}": ' + "; ".join(problems) +
                           ". MetaVol models positive balls and capsules only")


def uniform_scale(obj, frame):
    """The world matrix must map balls to balls: a rotation times one scale factor."""
    m = obj.matrix_world.to_3x3()
    gram = m.transposed() @ m
    s2 = gram[0][0]
    if not s2 > 0 or any(abs(gram[i][j] - (s2 if i == j else 0.0)) > 1e-6 * s2 for i in range(3) for j in range(3)):
        scale = tuple(round(v, 6) for v in obj.matrix_world.to_scale())
        raise MetaVolError(f'object "{obj.name}" at frame {frame}: its transform is not a rotation times one '
                           f"uniform scale (scale {scale}), so its balls would be ellipsoids; apply the scale first")
    return math.sqrt(s2)


def world_axis(obj, e):
    """A capsule's half-axis in world space, or None for a ball. Blender's capsule is the segment along the
    element's local x from -size_x to size_x (mball_tessellate: x clamped to [-expx, expx]), turned by the
    element's rotation; the object's matrix (a rotation times a uniform scale) takes it to world space."""
    if e.type != "CAPSULE":
        return None
    local = e.rotation @ mathutils.Vector((e.size_x, 0.0, 0.0))
    return list(obj.matrix_world.to_3x3() @ local)


def sample(obj, scene, first, last):
    """Per frame: (frame, threshold, [(world centre, world radius, stiffness, world half-axis or None) per
    element])."""
    frames = []
    for f in range(first, last + 1):
        scene.frame_set(f)
        scale = uniform_scale(obj, f)
        world = obj.matrix_world
        balls = [(list(world @ e.co), e.radius * scale, e.stiffness, world_axis(obj, e)) for e in obj.data.elements]
        frames.append((f, obj.data.threshold, balls))
    return frames


def check_constant(obj, frames):
    """MetaVol's scenes animate centres only: R and q are what it adjusts."""
    f0, t0, balls0 = frames[0]
    if not t0 > 0:
        raise MetaVolError(f'object "{obj.name}": threshold {t0:g}; MetaVol needs it > 0')
    for f, t, balls in frames[1:]:
        if t != t0:
            raise MetaVolError(f'object "{obj.name}": the threshold is animated ({t0:g} at frame {f0}, {t:g} at {f})')
        for i, ((_, r, q, a), (_, r0, q0, a0)) in enumerate(zip(balls, balls0)):
            if not math.isclose(r, r0, rel_tol=1e-6) or q != q0:
                raise MetaVolError(f'object "{obj.name}": element {i}\'s radius or stiffness changes at frame {f}; '
                                   "MetaVol keeps them itself, so they must hold still in the input")
            if a0 is not None and any(abs(x - x0) > 1e-6 * (1 + math.hypot(*a0)) for x, x0 in zip(a, a0)):
                raise MetaVolError(f'object "{obj.name}": capsule {i} turns or stretches at frame {f}; a MetaVol '
                                   "capsule's axis is fixed (its centre may move)")


def ball_member(c, r, q, a):
    ball = {"center": c, "radius": r, "density": q}
    if a is not None:
        ball["axis"] = a
    return ball


def scene_document(obj, frames, source):
    """The scene (metavol-scene version 2 when there are capsules, else 1): frame 0 is Blender's first
    frame; a ball that moves gets a key at every frame, so MetaVol's linear interpolation reproduces each
    sampled centre exactly."""
    first, threshold, balls0 = frames[0]
    capsules = any(a is not None for _, _, _, a in balls0)
    tracks = []
    for i, (c0, _, _, _) in enumerate(balls0):
        keys = [{"frame": k, "center": balls[i][0]} for k, (_, _, balls) in enumerate(frames)]
        if any(key["center"] != c0 for key in keys):
            tracks.append({"ball": i, "keys": keys})
    return {
        "format": "metavol-scene",
        "version": 2 if capsules else 1,
        "name": f"{obj.name} from {os.path.basename(source) or 'an unsaved file'}",
        "kernel": "blender",
        "threshold": threshold,
        "balls": [ball_member(*b) for b in balls0],
        "animation": {"frames": len(frames), "tracks": tracks},
        # Not part of the format (readers ignore it): where the frames came from.
        "blender": {"object": obj.name, "frame_start": first, "frame_end": frames[-1][0]},
    }


def write_atomically(path, text):
    """Through a temporary file beside the target, renamed over it: never a half-written file."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(prefix=".metavol-blender-", dir=folder)
    try:
        with os.fdopen(fd, "w") as out:
            out.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def family_members(obj):
    """Blender draws one surface for all metaball objects whose names share the part before the dot."""
    family = obj.name.split(".")[0]
    return [o.name for o in bpy.data.objects if o.type == "META" and o != obj and o.name.split(".")[0] == family]


def export_scene(obj, scene, first, last, path):
    """Checks the object and writes its scene to path; returns the number of frames."""
    others = family_members(obj)
    if others:
        print(f'metavol: warning: Blender merges "{obj.name}" with {", ".join(others)} into one surface; '
              f'only "{obj.name}" is exported', file=sys.stderr)
    check_elements(obj)
    frames = sample(obj, scene, first, last)
    check_constant(obj, frames)
    write_atomically(path, json.dumps(scene_document(obj, frames, bpy.data.filepath), indent=1) + "\n")
    return len(frames)


# --- import -------------------------------------------------------------------------------------------


def read_params(path, balls, frames):
    """{(frame, ball): (radius, density)} from `metavol animate --params`, every row checked against the
    object: one row per element and frame, nothing else."""
    table = {}
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows, None)
        # A scene with capsules adds their axes as the last columns; only radius and density are keyed.
        if header not in (PARAMS_HEADER, PARAMS_HEADER + AXIS_COLUMNS):
            raise MetaVolError(f"{path}: line 1: expected the header {','.join(PARAMS_HEADER)} "
                               f"(and {','.join(AXIS_COLUMNS)} for a scene with capsules)")
        for line, row in enumerate(rows, start=2):
            if len(row) != len(header):
                raise MetaVolError(f"{path}: line {line}: {len(row)} fields, expected {len(header)}")
            try:
                k, i = int(row[0]), int(row[1])
                radius, density = float(row[5]), float(row[6])
            except ValueError:
                raise MetaVolError(f"{path}: line {line}: frame and ball must be integers, radius and density numbers")
            if not 0 <= k < frames:
                raise MetaVolError(f"{path}: line {line}: frame {k}, but the object's range has {frames} frames "
                                   f"(0 to {frames - 1})")
            if not 0 <= i < balls:
                raise MetaVolError(f"{path}: line {line}: ball {i}, but the object has {balls} elements")
            if not (math.isfinite(radius) and radius > 0 and math.isfinite(density) and density > 0):
                raise MetaVolError(f"{path}: line {line}: radius and density must be finite and > 0")
            if (k, i) in table:
                raise MetaVolError(f"{path}: line {line}: frame {k}, ball {i} appears twice")
            table[(k, i)] = (radius, density)
    if len(table) != balls * frames:
        k, i = next((k, i) for k in range(frames) for i in range(balls) if (k, i) not in table)
        raise MetaVolError(f"{path}: {len(table)} rows for {balls} elements x {frames} frames; the first missing "
                           f"is frame {k}, ball {i}")
    return table


def check_stiffness(obj, table, first):
    """Blender clamps stiffness silently at its maximum; refuse instead, before anything is keyed."""
    stiffness_max = obj.data.elements[0].bl_rna.properties["stiffness"].hard_max
    for (k, i), (_, density) in sorted(table.items()):
        if density > stiffness_max:
            raise MetaVolError(f"frame {first + k}, element {i}: stiffness {density:g} is past Blender's maximum "
                               f"{stiffness_max:g}")


def key_elements(obj, scene, table, first, frames):
    """Keys each element's radius (R over the object's uniform scale at that frame) and stiffness (q)."""
    check_stiffness(obj, table, first)
    for k in range(frames):
        scene.frame_set(first + k)
        scale = uniform_scale(obj, first + k)
        for i, e in enumerate(obj.data.elements):
            radius, density = table[(k, i)]
            e.radius = radius / scale
            e.stiffness = density
            e.keyframe_insert("radius", frame=first + k)
            e.keyframe_insert("stiffness", frame=first + k)


def check_output(path):
    if not path.endswith(".blend"):
        raise MetaVolError(f"--out {path}: must end in .blend")
    if bpy.data.filepath and os.path.realpath(path) == os.path.realpath(bpy.data.filepath):
        raise MetaVolError(f"--out {path} is the input file; MetaVol writes a new file and never overwrites it")


def save_new_file(path):
    """Through a temporary name beside the target: a failed save leaves no half-written .blend."""
    temporary = os.path.join(os.path.dirname(os.path.abspath(path)), f".metavol-import-{os.getpid()}.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=temporary, copy=True, check_existing=False)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)


# --- command line -------------------------------------------------------------------------------------


def argument_parser(prog, description, object_help, out_help):
    """The options both scripts take: the object, the file written and the frame range."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("--object", required=True, help=object_help)
    parser.add_argument("--out", required=True, help=out_help)
    parser.add_argument("--frames", help="A:B, both included (default: the scene's frame range)")
    return parser


def script_arguments():
    """The arguments after Blender's own "--"."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def run_script(name, main):
    """Runs main, turning bad input into one line on stderr and exit code 2 (as metavol does)."""
    try:
        main()
    except (MetaVolError, OSError) as e:
        print(f"{name}: error: {e}", file=sys.stderr)
        sys.exit(2)


# --- add-on -------------------------------------------------------------------------------------------


def clear_previous_keys(obj, first):
    """A second run starts from the first frame's R and q: MetaVol's own keys from an earlier run (radius
    and stiffness curves) are removed, with each element left at its value at the first frame."""
    action = obj.data.animation_data.action if obj.data.animation_data else None
    if action is None:
        return
    curves = [c for c in action.fcurves if c.data_path.startswith("elements[")
              and c.data_path.endswith(("].radius", "].stiffness"))]
    for c in curves:
        value = c.evaluate(first)
        element = obj.data.path_resolve(c.data_path.rsplit(".", 1)[0])
        action.fcurves.remove(c)
        setattr(element, c.data_path.rsplit(".", 1)[1], value)


def animate_command(executable, scene_path, params_path, settings):
    return [executable, "animate", scene_path, "--params", params_path, "--mode", settings.mode,
            "--tolerance", repr(settings.tolerance), "--control", settings.control]


class Stopped(Exception):
    """Esc: raised from the progress callback, which stops metavol.animate at its next check."""


class InProcessRun:
    """metavol.animate on a thread of its own: the call releases the GIL, so Blender keeps drawing, and its
    progress callback hands the share done to the modal operator and stops the run on Esc."""

    def __init__(self, scene_path, mode, tolerance, control):
        self.share, self.stop, self.run, self.error = 0.0, False, None, None
        scene = metavol.Scene.load(scene_path)
        self.thread = threading.Thread(target=self._work, args=(scene, mode, tolerance, control), daemon=True)
        self.thread.start()

    def _progress(self, share):
        self.share = share
        if self.stop:
            raise Stopped("stopped (Esc); nothing was keyed")

    def _work(self, scene, mode, tolerance, control):
        try:
            self.run = metavol.animate(scene, mode=mode, tolerance=tolerance, control=control, progress=self._progress)
        except Exception as e:  # reported on Blender's thread, in _finish
            self.error = e

    def running(self):
        return self.thread.is_alive()

    def table(self):
        """{(frame, ball): (radius, density)}, as read_params gives it from a params table."""
        if self.error is not None:
            raise MetaVolError(str(self.error))
        r, q = self.run.radii, self.run.densities
        return {(k, i): (float(r[k, i]), float(q[k, i])) for k in range(r.shape[0]) for i in range(r.shape[1])}


def progress_share(line):
    """The share of the predicted work in a progress line of metavol ("... (45 % of the predicted work")."""
    head, sep, _ = line.partition(" % of the predicted work")
    if not sep:
        return None
    try:
        return float(head.rsplit("(", 1)[1]) / 100
    except (IndexError, ValueError):
        return None


class MetaVolPreferences(bpy.types.AddonPreferences):
    bl_idname = __name__
    executable: bpy.props.StringProperty(
        name="metavol", subtype="FILE_PATH", default="metavol",
        description="The metavol executable (a full path, or a name found on PATH)")
    in_process: bpy.props.BoolProperty(
        name="In-process", default=True,
        description="Run MetaVol inside Blender when its Python can import the metavol module")

    def draw(self, context):
        self.layout.prop(self, "executable")
        self.layout.prop(self, "in_process")


class MetaVolSettings(bpy.types.PropertyGroup):
    mode: bpy.props.EnumProperty(
        name="Mode", default="global",
        items=[("global", "Global", "Every ball of a body gets the same weight"),
               ("local", "Local", "Balls near the motion change most (weights from the metaball graph)"),
               ("none", "None", "No adjustment: shows how the volume drifts")])
    tolerance: bpy.props.FloatProperty(
        name="Tolerance", default=1e-4, min=1e-8, max=0.1, precision=6,
        description="Relative volume error allowed per body and frame")
    control: bpy.props.EnumProperty(
        name="Adjust", default="rq",
        items=[("rq", "Radius and stiffness", "Scale R and q together (the paper's method)"),
               ("q", "Stiffness", "Scale q only"), ("r", "Radius", "Scale R only")])


class METAVOL_OT_keep_volume(bpy.types.Operator):
    """Export this metaball object, run metavol animate, and key radius and stiffness on every frame"""
    bl_idname = "metavol.keep_volume"
    bl_label = "Keep Volume"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "META"

    def _start(self, context):
        obj, scene = context.object, context.scene
        self._first, self._last = scene.frame_start, scene.frame_end
        clear_previous_keys(obj, self._first)
        self._folder = tempfile.TemporaryDirectory(prefix="metavol-")
        scene_path = os.path.join(self._folder.name, "scene.json")
        self._params = os.path.join(self._folder.name, "params.csv")
        export_scene(obj, scene, self._first, self._last, scene_path)
        preferences = context.preferences.addons[__name__].preferences
        settings = obj.data.metavol
        if metavol is not None and preferences.in_process:
            try:
                return InProcessRun(scene_path, settings.mode, settings.tolerance, settings.control)
            except ValueError as e:
                raise MetaVolError(str(e))
        executable = preferences.executable
        command = animate_command(bpy.path.abspath(executable), scene_path, self._params, settings)
        try:
            return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        except OSError as e:
            raise MetaVolError(f"cannot run {command[0]} ({e.strerror}); set its path in the add-on's preferences")

    def _finish(self, context, process, out, err):
        obj = context.object
        frames = self._last - self._first + 1
        if isinstance(process, InProcessRun):
            key_elements(obj, context.scene, process.table(), self._first, frames)
            v = process.run.volumes
            self.report({"INFO"}, f"MetaVol: keyed {len(obj.data.elements)} elements over frames {self._first} to "
                                  f"{self._last} (in-process); total volume {v[0]:.6g} to {v[-1]:.6g}")
            return
        if process.returncode != 0:
            raise MetaVolError(err.strip().splitlines()[-1] if err.strip() else f"metavol exited {process.returncode}")
        table = read_params(self._params, len(obj.data.elements), frames)
        key_elements(obj, context.scene, table, self._first, frames)
        summary = next((line for line in out.splitlines() if line.startswith("total volume")), "done")
        self.report({"INFO"}, f"MetaVol: keyed {len(obj.data.elements)} elements over frames {self._first} to "
                              f"{self._last}; {summary}")

    def execute(self, context):
        try:
            process = self._start(context)
            if isinstance(process, InProcessRun):
                process.thread.join()
                out = err = ""
            else:
                out, err = process.communicate()
            self._finish(context, process, out, err)
        except MetaVolError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}

    def invoke(self, context, event):
        try:
            self._process = self._start(context)
        except MetaVolError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self._timer = context.window_manager.event_timer_add(0.25, window=context.window)
        context.window_manager.progress_begin(0, 1)
        context.window_manager.modal_handler_add(self)
        if isinstance(self._process, InProcessRun):
            return {"RUNNING_MODAL"}
        # Pipes are read on threads: the window stays responsive, and neither pipe can fill and stall metavol.
        self._lines = {"out": [], "err": []}
        self._readers = [threading.Thread(target=lambda p=pipe, k=key: self._lines[k].extend(p), daemon=True)
                         for pipe, key in ((self._process.stdout, "out"), (self._process.stderr, "err"))]
        for reader in self._readers:
            reader.start()
        return {"RUNNING_MODAL"}

    def _report_progress(self, context):
        """The share done in the status bar; True while MetaVol runs."""
        if isinstance(self._process, InProcessRun):
            context.window_manager.progress_update(self._process.share)
            context.workspace.status_text_set(f"MetaVol: {self._process.share:.0%} of the predicted work (Esc stops)")
            return self._process.running()
        err = self._lines["err"]
        share = progress_share(err[-1]) if err else None
        if share is not None:
            context.window_manager.progress_update(share)
            context.workspace.status_text_set(f"MetaVol: {err[-1].strip()} (Esc stops)")
        if self._process.poll() is None:
            return True
        for reader in self._readers:
            reader.join()
        return False

    def modal(self, context, event):
        in_process = isinstance(self._process, InProcessRun)
        if event.type == "ESC":
            if in_process:
                self._process.stop = True
            else:
                self._process.terminate()
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        if self._report_progress(context):
            return {"RUNNING_MODAL"}
        context.window_manager.event_timer_remove(self._timer)
        context.window_manager.progress_end()
        context.workspace.status_text_set(None)
        try:
            lines = {"out": [], "err": []} if in_process else self._lines
            self._finish(context, self._process, "".join(lines["out"]), "".join(lines["err"]))
        except MetaVolError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class DATA_PT_metavol(bpy.types.Panel):
    bl_label = "MetaVol"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "data"

    @classmethod
    def poll(cls, context):
        return context.meta_ball is not None

    def draw(self, context):
        settings = context.meta_ball.metavol
        layout = self.layout
        layout.use_property_split = True
        layout.prop(settings, "mode")
        layout.prop(settings, "tolerance")
        layout.prop(settings, "control")
        layout.operator(METAVOL_OT_keep_volume.bl_idname, icon="MOD_FLUIDSIM")
        layout.label(text=f"Frames {context.scene.frame_start} to {context.scene.frame_end}, positive balls and capsules")


CLASSES = (MetaVolPreferences, MetaVolSettings, METAVOL_OT_keep_volume, DATA_PT_metavol)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.MetaBall.metavol = bpy.props.PointerProperty(type=MetaVolSettings)


def unregister():
    del bpy.types.MetaBall.metavol
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
