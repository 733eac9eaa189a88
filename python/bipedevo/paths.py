"""Where bipedevo's programs and its checkout are: the one place every command looks them up.

Programs (bipedevo-master, bipedevo-worker, bipedevo-robustness, ...) are found, in this order:
the folder $BIPEDEVO_BIN names; the build/ of the checkout the command runs in; the PATH (an
installed bipedevo, the .deb or `cmake --install`).

The checkout (the folder holding data/, docs/ and studies/files/, where the study commands read
committed runs and write pages) is $BIPEDEVO_CHECKOUT, or the nearest folder at or above the
current one that holds studies/files/ and data/.
"""
from __future__ import annotations

import functools
import os
import shutil

# Each program and its folder under build/.
_BUILD_FOLDERS = {"bipedevo-master": "master", "bipedevo-worker": "worker", "bipedevo-worker-serve": "worker",
                  "bipedevo-robustness": "tools", "bipedevo-status": "tools", "bipedevo-keygen": "tools",
                  "bipedevo-open-loop-search": "tools", "bipedevo-dashboard": "dashboard"}


class NotFound(RuntimeError):
    """A program or the checkout is not where bipedevo looks; the message says where it looked."""


def _is_checkout(folder: str) -> bool:
    return os.path.isdir(os.path.join(folder, "studies", "files")) and os.path.isdir(os.path.join(folder, "data"))


@functools.cache
def _found_checkout() -> str | None:
    named = os.environ.get("BIPEDEVO_CHECKOUT")
    if named:
        return os.path.abspath(named)
    folder = os.path.abspath(os.getcwd())
    while True:
        if _is_checkout(folder):
            return folder
        parent = os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent


def checkout() -> str:
    """The checkout's top folder; NotFound, naming what is looked for, outside one."""
    found = _found_checkout()
    if found is None:
        raise NotFound("not inside a bipedevo checkout (no folder at or above "
                       f"{os.getcwd()} holds studies/files/ and data/): run the command in one, or set "
                       "BIPEDEVO_CHECKOUT")
    if not _is_checkout(found):
        raise NotFound(f"BIPEDEVO_CHECKOUT={found} holds no studies/files/ and data/")
    return found


def top() -> str:
    """The checkout if there is one, else the current folder: where a command's default paths start."""
    return _found_checkout() or os.path.abspath(os.getcwd())


def in_checkout(*parts: str) -> str:
    """A path inside the checkout (see `top`)."""
    return os.path.join(top(), *parts)


def program(name: str) -> str:
    """The path of bipedevo program NAME; NotFound, naming every place looked in, when it is in none."""
    looked = []
    named = os.environ.get("BIPEDEVO_BIN")
    if named:
        path = os.path.join(named, name)
        if os.access(path, os.X_OK):
            return path
        looked.append(path + " ($BIPEDEVO_BIN)")
    home = _found_checkout()
    if home and name in _BUILD_FOLDERS:
        path = os.path.join(home, "build", _BUILD_FOLDERS[name], name)
        if os.access(path, os.X_OK):
            return path
        looked.append(path + " (the checkout's build)")
    path = shutil.which(name)
    if path:
        return path
    looked.append("the PATH")
    raise NotFound(f"no {name}: looked in {', '.join(looked)}; build bipedevo (bash tools/build.sh), "
                   "install it, or set BIPEDEVO_BIN to the folder that holds it")
