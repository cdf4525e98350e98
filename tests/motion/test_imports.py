import subprocess
import sys


def test_motion_imports_only_numpy_and_scipy():
    code = ("import sys, bodyformer.motion; "
            "print(' '.join({m.split('.')[0] for m in sys.modules}))")
    loaded = set(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                check=True).stdout.split())
    third_party = {m for m in loaded - set(sys.stdlib_module_names) if not m.startswith("_")}
    assert third_party <= {"bodyformer", "numpy", "scipy"}, third_party
