"""Installing the package generates its wire module, bipedevo/v2/bipedevo_pb2.py, from the proto file
with protoc (Debian's protobuf-compiler): from ../proto/ in a checkout, or the folder $BIPEDEVO_PROTO
names. Everything else is in pyproject.toml."""
import os
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
PROTO = "bipedevo/v2/bipedevo.proto"
OUT = os.path.join(HERE, "bipedevo", "v2", "bipedevo_pb2.py")


def generate():
    folder = os.environ.get("BIPEDEVO_PROTO", os.path.join(HERE, "..", "proto"))
    source = os.path.join(folder, PROTO)
    if not os.path.isfile(source):
        raise SystemExit(f"bipedevo: no {PROTO} under {folder}: install from a checkout (pip install ./python) "
                         "or set BIPEDEVO_PROTO to the folder holding it")
    if os.path.isfile(OUT) and os.path.getmtime(OUT) >= os.path.getmtime(source):
        return
    protoc = shutil.which("protoc")
    if protoc is None:
        raise SystemExit("bipedevo: protoc is needed to generate the wire module (apt-get install protobuf-compiler)")
    subprocess.run([protoc, f"--python_out={HERE}", "-I", folder, source], check=True)


class BuildWithWire(build_py):
    def run(self):
        generate()
        super().run()


setup(cmdclass={"build_py": BuildWithWire})
