"""The library stands alone: importing it pulls in nothing of soccer, nor rich/typer."""

import subprocess
import sys

MODULES = ["spqr.deliberation.pnp", "spqr.deliberation.pnp.verify",
           "spqr.deliberation.pnp.language", "spqr.deliberation.pnp.multirobot",
           "spqr.deliberation.pnp.debugger", "spqr.deliberation.pnp.library"]


def test_importing_the_library_loads_only_itself_and_allowed_packages():
    code = ("import sys\n" + "".join(f"import {m}\n" for m in MODULES) +
            "print('\\n'.join(sorted(sys.modules)))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True).stdout.split()
    ours = [m for m in loaded if m.startswith("spqr")]
    assert all(m in ("spqr", "spqr.deliberation") or m.startswith("spqr.deliberation.pnp")
               for m in ours), ours
    assert not [m for m in loaded if m.split(".")[0] in ("rich", "typer")]
