"""MetaVol for Blender: keep the volume of a metaball animation (docs/blender.md), the add-on.

It adds a MetaVol panel to a metaball object's Data properties whose button exports the object's family
(every metaball object Blender draws as one surface with it), runs MetaVol and keys the result into each
member: in-process through the metavol module when Blender's Python can import it, else `metavol animate`,
with the executable's path as the add-on's preference. The steps themselves are metavol_io.py's, which the
add-on's zip carries beside this file (scripts/blender/make_addon.py builds it).
"""
import os
import subprocess
import tempfile
import threading

import bpy

try:
    from . import metavol_io as mvb  # installed: the add-on's package
except ImportError:
    import metavol_io as mvb  # run from scripts/blender

try:
    import metavol  # MetaVol's engine in Blender's own Python (docs/python.md): no process to start
except ImportError:
    metavol = None

bl_info = {
    "name": "MetaVol: keep metaball volume",
    "author": "MetaVol",
    "version": (0, 2, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Data (metaball) > MetaVol",
    "description": "Keyframes radius and stiffness so that each body of a metaball animation keeps its volume",
    "category": "Animation",
}

MetaVolError = mvb.MetaVolError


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
    """Export this metaball object's family, run metavol animate, and key radius and stiffness on every frame"""
    bl_idname = "metavol.keep_volume"
    bl_label = "Keep Volume"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "META"

    def _start(self, context):
        scene = context.scene
        self._first, self._last = scene.frame_start, scene.frame_end
        self._objects = mvb.family(context.object, scene)
        mvb.clear_previous_keys(self._objects, self._first)
        self._folder = tempfile.TemporaryDirectory(prefix="metavol-")
        scene_path = os.path.join(self._folder.name, "scene.json")
        self._params = os.path.join(self._folder.name, "params.csv")
        _, self._balls, _ = mvb.export_scene(context.object, scene, self._first, self._last, scene_path)
        preferences = context.preferences.addons[__name__].preferences
        settings = context.object.data.metavol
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

    def _keyed(self):
        names = ", ".join(f'"{o.name}"' for o in self._objects)
        return f"MetaVol: keyed {len(self._balls)} elements of {names} over frames {self._first} to {self._last}"

    def _finish(self, context, process, out, err):
        frames = self._last - self._first + 1
        if isinstance(process, InProcessRun):
            mvb.key_elements(self._balls, context.scene, process.table(), self._first, frames)
            v = process.run.volumes
            self.report({"INFO"}, f"{self._keyed()} (in-process); total volume {v[0]:.6g} to {v[-1]:.6g}")
            return
        if process.returncode != 0:
            raise MetaVolError(err.strip().splitlines()[-1] if err.strip() else f"metavol exited {process.returncode}")
        table = mvb.read_params(self._params, len(self._balls), frames)
        mvb.key_elements(self._balls, context.scene, table, self._first, frames)
        summary = next((line for line in out.splitlines() if line.startswith("total volume")), "done")
        self.report({"INFO"}, f"{self._keyed()}; {summary}")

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
        objects = mvb.family(context.object, context.scene) if context.object is not None else []
        others = f", with {len(objects) - 1} more object{'s' if len(objects) > 2 else ''}" if len(objects) > 1 else ""
        layout.label(text=f"Frames {context.scene.frame_start} to {context.scene.frame_end}{others}")


CLASSES = (MetaVolPreferences, MetaVolSettings, METAVOL_OT_keep_volume, DATA_PT_metavol)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.MetaBall.metavol = bpy.props.PointerProperty(type=MetaVolSettings)


def unregister():
    del bpy.types.MetaBall.metavol
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
