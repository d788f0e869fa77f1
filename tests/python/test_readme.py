"""The Python example of README.md runs as written on swath synth's scene."""

import os
import re
import pathlib

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_example_runs(scene, scratch):
    text = README.read_text()
    section = text[text.index("## Python\n"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    (scratch / "scene").symlink_to(scene)
    here = os.getcwd()
    os.chdir(scratch)
    try:
        exec(compile(code, str(README), "exec"), {})
    finally:
        os.chdir(here)
    for name in ["lut.tif", "geoloc.tif", "geoloc.vrt", "ortho.tif"]:
        assert (scratch / name).exists(), name
