# The Blender add-on driven by Blender headless (skipped where `blender` is absent).
import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
BLENDER = shutil.which("blender")
pytestmark = pytest.mark.skipif(BLENDER is None, reason="blender is not installed (scripts/bootstrap blender)")


def blender(script, *args, env=None):
    return subprocess.run([BLENDER, "-b", "--factory-startup", "--python-exit-code", "1", "--python", script,
                           "--", *args], capture_output=True, text=True, env=env, timeout=300)


@pytest.fixture(scope="module")
def addon_zip(tmp_path_factory):
    target = tmp_path_factory.mktemp("addon") / "symmetric_remesh.zip"
    subprocess.run([sys.executable, os.path.join(os.environ["SYMREMESH_SOURCE"], "scripts", "make-blender-addon"),
                    os.environ["SYMREMESH_BUILD"], str(target)], check=True)
    return target


def test_addon_in_blender(tmp_path, addon_zip):
    # The add-on installs into a scripts folder of the test's own, not the user's.
    env = dict(os.environ, BLENDER_USER_SCRIPTS=str(tmp_path / "scripts"), BLENDER_USER_CONFIG=str(tmp_path / "config"))
    env.pop("PYTHONPATH", None)  # the bundled module, not the build tree's
    r = blender(os.path.join(HERE, "blender_addon_check.py"), str(addon_zip), env=env)
    print(r.stdout[-4000:], r.stderr[-4000:])
    assert r.returncode == 0
    assert "blender add-on checks:" in r.stdout and ", 0 failed" in r.stdout


def test_build_tree_module_imports_in_blender(tmp_path):
    script = tmp_path / "import_check.py"
    script.write_text("import symremesh, numpy\n"
                      "print('imported', symremesh.__file__, symremesh.load.__doc__ is not None)\n")
    r = subprocess.run([BLENDER, "-b", "--factory-startup", "--python-use-system-env", "--python-exit-code", "1",
                        "--python", str(script)], capture_output=True, text=True, timeout=120)
    print(r.stdout[-2000:], r.stderr[-2000:])
    assert r.returncode == 0 and "imported" in r.stdout
