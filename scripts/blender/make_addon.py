"""Builds the MetaVol add-on for Blender's Install... button: a zip holding the package metavol_blender, the
add-on (metavol_blender.py as its __init__.py) with the steps it runs (metavol_io.py) beside it.

    python3 scripts/blender/make_addon.py [OUT.zip]      (default: metavol_blender.zip in the current folder)
"""
import os
import sys
import zipfile

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "metavol_blender.zip"
temporary = out + ".part"
with zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as z:
    z.write(os.path.join(here, "metavol_blender.py"), "metavol_blender/__init__.py")
    z.write(os.path.join(here, "metavol_io.py"), "metavol_blender/metavol_io.py")
os.replace(temporary, out)
print(f"make_addon: {out}")
